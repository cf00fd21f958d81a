#!/usr/bin/env python3
"""Runs every shipped scene headless and tabulates its sound report.

  python3 sandbox/tools/sound_table.py [--exe build/sandbox/app/minnaert-sandbox]
                                       [--scenes scenes] [--out out/sound_table]
                                       [--csv docs/bench/sound_scenes.csv] [--doc docs/AUDIO.md]
                                       [--duration S] [--only NAME ...]

Each scene runs with its own duration (or --duration) and writes sound.wav and
sound_report.json under --out/<scene>; the figures of every report go to --csv,
and the block <!-- BEGIN sound_scenes --> ... <!-- END sound_scenes --> of --doc
is rewritten from that CSV. With --only, the other scenes' rows are kept from
the existing CSV.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

FIELDS = ["scene", "duration_s", "peak_dbfs", "clipped_samples", "limiter_fraction", "dc_max",
          "loudness_lufs", "balance_db", "silent_windows", "silent_max_dbfs", "silence_ok", "impacts",
          "impacts_voiced", "impacts_heard", "impact_peak_median_dbfs", "impact_peak_max_dbfs", "click_ratio_db", "clicks_ok",
          "onsets", "ok"]


def row(scene, r):
    def num(x, fmt="{:.1f}"):
        return "" if x is None else fmt.format(x)
    imp = r["impacts"]
    return {
        "scene": scene,
        "duration_s": num(r["duration"], "{:.2f}"),
        "peak_dbfs": num(r["peak"]["dbfs"]),
        "clipped_samples": r["clippedSamples"],
        "limiter_fraction": num(r["limiter"]["fraction"], "{:.4f}"),
        "dc_max": num(r["dcOffset"]["maxAbs"], "{:.1e}"),
        "loudness_lufs": num(r["loudness"]["integratedLufs"]),
        "balance_db": num(r["balanceDb"]),
        "silent_windows": r["windows"]["expectedSilent"],
        "silent_max_dbfs": num(r["windows"]["silentMaxDbfs"]),
        "silence_ok": int(r["windows"]["silenceOk"]),
        "impacts": imp["count"],
        "impacts_voiced": imp["impactsVoiced"],
        "impacts_heard": imp["impactsHeard"],
        "impact_peak_median_dbfs": num(imp.get("peakMedianDbfs")),
        "impact_peak_max_dbfs": num(imp.get("peakMaxDbfs")),
        "click_ratio_db": num(r["clicks"]["clickRatioDb"]),
        "clicks_ok": int(r["clicks"]["clicksOk"]),
        "onsets": r["onsets"]["count"],
        "ok": int(r["ok"]),
    }


def markdown(rows):
    out = ["| scene | s | peak dBFS | clipped | limiter | DC | LUFS | L/R dB | silent windows (max dBFS) | "
           "impacts voiced, heard / all | impact peak dBFS (median, max) | click ratio dB | ok |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        silent = f"{r['silent_windows']} ({r['silent_max_dbfs'] or 'silent'})"
        peaks = f"{r['impact_peak_median_dbfs']}, {r['impact_peak_max_dbfs']}" if r["impact_peak_median_dbfs"] else "-"
        out.append(f"| {r['scene']} | {r['duration_s']} | {r['peak_dbfs'] or 'silent'} | {r['clipped_samples']} | "
                   f"{float(r['limiter_fraction']):.1%} | {r['dc_max']} | {r['loudness_lufs'] or '-'} | "
                   f"{r['balance_db']} | {silent} | {r['impacts_voiced']}, {r['impacts_heard']} / {r['impacts']} | {peaks} | "
                   f"{r['click_ratio_db']} | {'yes' if int(r['ok']) else 'no'} |")
    return "\n".join(out)


def replace(doc, name, table):
    begin, end = f"<!-- BEGIN {name} -->\n", f"<!-- END {name} -->"
    b, e = doc.find(begin), doc.find(end)
    if b < 0 or e < 0:
        sys.exit(f"sound_table.py: no block {name} in the document")
    return doc[:b + len(begin)] + table + "\n" + doc[e:]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--exe", default="build/sandbox/app/minnaert-sandbox")
    p.add_argument("--scenes", default="scenes")
    p.add_argument("--out", default="out/sound_table")
    p.add_argument("--csv", default="docs/bench/sound_scenes.csv")
    p.add_argument("--doc", default="docs/AUDIO.md")
    p.add_argument("--duration", type=float, help="simulated seconds for every scene (default: each scene's own)")
    p.add_argument("--only", nargs="*", help="run only these scenes (names without .json)")
    a = p.parse_args()
    if not os.access(a.exe, os.X_OK):
        sys.exit(f"sound_table.py: {a.exe} is not an executable (build first)")
    names = sorted(f[:-5] for f in os.listdir(a.scenes) if f.endswith(".json"))
    if a.only:
        unknown = set(a.only) - set(names)
        if unknown:
            sys.exit(f"sound_table.py: no scene {', '.join(sorted(unknown))} in {a.scenes}")
    rows = {}
    if a.only and os.path.exists(a.csv):
        with open(a.csv) as f:
            rows = {r["scene"]: r for r in csv.DictReader(f)}
    for name in names:
        if a.only and name not in a.only:
            continue
        out = os.path.join(a.out, name)
        cmd = [a.exe, "--headless", "-q", "--frames-every", "0", "--snapshots-every", "0", "--no-mp4",
               "--no-trace", "-o", out, os.path.join(a.scenes, name + ".json")]
        if a.duration:
            cmd[1:1] = ["-d", str(a.duration)]
        print("sound_table.py:", " ".join(cmd), flush=True)
        run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        report = os.path.join(out, "sound_report.json")
        if run.returncode != 0 or not os.path.exists(report):
            sys.exit(f"sound_table.py: {name} failed (exit {run.returncode}): {run.stderr.strip()[-400:]}")
        with open(report) as f:
            rows[name] = row(name, json.load(f))
    ordered = [rows[n] for n in names if n in rows]
    os.makedirs(os.path.dirname(a.csv) or ".", exist_ok=True)
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(ordered)
    with open(a.doc) as f:
        doc = f.read()
    with open(a.doc, "w") as f:
        f.write(replace(doc, "sound_scenes", markdown(ordered)))
    print(f"sound_table.py: {len(ordered)} scenes -> {a.csv}, {a.doc}")


if __name__ == "__main__":
    main()
