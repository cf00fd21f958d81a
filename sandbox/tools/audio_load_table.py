#!/usr/bin/env python3
"""Tabulates the loaded audio benchmark (bench_audio --loaded) in docs/AUDIO.md.

  python3 sandbox/tools/audio_load_table.py [--csv docs/bench/audio_load.csv] [--doc docs/AUDIO.md]

Each run of `bench_audio --loaded --csv docs/bench/audio_load.csv --label TEXT ...`
appends one row to the CSV; this rewrites the block
<!-- BEGIN audio_load --> ... <!-- END audio_load --> of --doc from every row, in
the CSV's order.
"""
import argparse
import csv
import sys


def markdown(rows):
    out = ["| run | s | load mean (max) | workers / cores | audio thread | buffer, latency | "
           "underruns | late callbacks | events | late | latency p50 / p99 / max ms | push p99 ms | "
           "wake-up p99.9 / max ms | pass |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        period = 1000.0 * float(r["buffer_frames"]) / 48000.0
        late = "%s (%.3f %%)" % (r["late"], float(r["late_pct"]))
        paced = r["device"] == "paced"  # the wake-ups are the paced device's own figure
        wake = "%s / %s" % (r["wake_p999_ms"], r["wake_max_ms"]) if paced else "-"
        out.append("| %s | %s | %s (%s) | %s / %s | %s | %s (%.1f ms), %s ms | %s | %s | %s | %s | %s / %s / %s | %s | %s | %s |" % (
            r["label"].replace(";", ","), r["seconds"], r["load_mean"], r["load_max"], r["workers"], r["hardware"],
            r["priority"].replace(";", ","), r["buffer_frames"], period, r["latency_ms"], r["underruns"],
            r["late_callbacks"], r["events"], late, r["p50_ms"], r["p99_ms"], r["max_ms"], r["push_p99_ms"],
            wake, "yes" if r["pass"] == "1" else "no"))
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", default="docs/bench/audio_load.csv")
    ap.add_argument("--doc", default="docs/AUDIO.md")
    a = ap.parse_args()
    with open(a.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    begin, end = "<!-- BEGIN audio_load -->", "<!-- END audio_load -->"
    with open(a.doc) as f:
        doc = f.read()
    if begin not in doc or end not in doc:
        sys.exit("%s: no %s ... %s block" % (a.doc, begin, end))
    head, rest = doc.split(begin, 1)
    _, tail = rest.split(end, 1)
    with open(a.doc, "w") as f:
        f.write(head + begin + "\n" + markdown(rows) + "\n" + end + tail)
    print("%s: %d runs from %s" % (a.doc, len(rows), a.csv))


if __name__ == "__main__":
    main()
