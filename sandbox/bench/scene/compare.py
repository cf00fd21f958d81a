#!/usr/bin/env python3
"""Small scenes against an earlier build of the project, measured in the same run.

Runs two minnaert-sandbox builds (each with its own scenes/ folder) in turn on the same
cases, every output off, 2 threads, and prints the medians of the real-time factor, steps
per simulated second and each SPH stage's mean ms per step, with the ratios new / base.
Writes CSV (default docs/bench/scenes_vs_base.csv) and, with --markdown, the table that
docs/BENCHMARKS.md shows.

  python3 sandbox/bench/scene/compare.py --base /path/to/old/checkout [--base-build build]
      [--new .] [--new-build build] [--runs 3] [--seconds 2] [--csv PATH] [--markdown]

Cases: drop_into_pool.json liquid only (its "air" removed, "solver": {"method": "dfsph",
"tolerance": 0.001}) and default.json as shipped by each checkout. Build the old checkout with
`git worktree add ../base REV && cmake -S ../base -B ../base/build && cmake --build
../base/build --target minnaert-sandbox`.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

STAGES = ["sph.grid", "sph.density", "sph.forces", "sph.divergence", "sph.pressure", "sph.integrate"]


def case_files(src, tmp, tag):
    """The two cases' scene files for the checkout at src (written to tmp)."""
    with open(os.path.join(src, "scenes", "drop_into_pool.json")) as f:
        dip = json.load(f)
    dip.pop("air", None)
    dip["solver"] = {"method": "dfsph", "tolerance": 0.001}
    dip["name"] = "drop_into_pool_liquid"
    dip_path = os.path.join(tmp, f"{tag}_drop_into_pool_liquid.json")
    with open(dip_path, "w") as f:
        json.dump(dip, f)
    return [("drop_into_pool, liquid only", dip_path), ("default.json", os.path.join(src, "scenes", "default.json"))]


def run(exe, scene, seconds, out):
    cmd = [exe, scene, "--headless", "-q", "--no-audio", "--frames-every", "0", "--snapshots-every", "0",
           "--no-trace", "--no-mp4", "-j", "2", "-d", str(seconds), "-o", out]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "metrics.json")) as f:
        m = json.load(f)
    systems = {s["name"]: s["meanMs"] for s in m["systems"]}
    r = {"rtf": m["simulationRealTimeFactor"], "steps_per_s": m["steps"] / m["simulatedTime"],
         "particles": m["counts"]["particles"]}
    # The earlier build ran the divergence solve before the forces; the stage names are the same.
    for s in STAGES:
        r[s] = systems.get(s, 0.0)
    r["ms_per_step"] = m["simulationWallTime"] * 1e3 / m["steps"]
    return r


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--base", required=True, help="the earlier checkout")
    p.add_argument("--base-build", default="build")
    p.add_argument("--new", default=".")
    p.add_argument("--new-build", default="build")
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--seconds", type=float, default=2.0)
    p.add_argument("--csv", default="docs/bench/scenes_vs_base.csv")
    p.add_argument("--markdown", action="store_true", help="print the docs table too")
    a = p.parse_args()
    exes = {tag: os.path.join(root, build, "sandbox", "app", "minnaert-sandbox")
            for tag, root, build in (("base", a.base, a.base_build), ("new", a.new, a.new_build))}
    for tag, exe in exes.items():
        if not os.access(exe, os.X_OK):
            sys.exit(f"compare.py: no {tag} sandbox at {exe} (build it first)")
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        cases = {tag: case_files(a.base if tag == "base" else a.new, tmp, tag) for tag in exes}
        for k in range(a.runs):
            for i in range(len(cases["new"])):
                for tag in ("base", "new"):  # interleaved: base, new, base, new ...
                    name, scene = cases[tag][i]
                    r = run(exes[tag], scene, a.seconds, os.path.join(tmp, f"out_{tag}"))
                    results.setdefault((name, tag), []).append(r)
                    print(f"run {k + 1}/{a.runs} {tag:4s} {name}: {r['rtf']:.3f}x real time, "
                          f"{r['ms_per_step']:.2f} ms/step", flush=True)
    keys = ["particles", "rtf", "steps_per_s", "ms_per_step"] + STAGES
    rows = []
    for (name, tag), rs in results.items():
        row = {"case": name, "build": tag, "runs": len(rs)}
        for key in keys:
            row[key] = statistics.median(r[key] for r in rs)
        rows.append(row)
    os.makedirs(os.path.dirname(a.csv) or ".", exist_ok=True)
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["case", "build", "runs"] + keys)
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {a.csv}")
    if a.markdown:
        print(markdown(rows))


def markdown(rows):
    by = {(r["case"], r["build"]): r for r in rows}
    cases = list(dict.fromkeys(r["case"] for r in rows))
    out = ["| case | build | particles | real-time factor | steps per simulated s | ms per step | "
           + " | ".join(s.replace("sph.", "") for s in STAGES) + " |",
           "|---|---|---|---|---|---|" + "---|" * len(STAGES)]
    for c in cases:
        b, n = by[(c, "base")], by[(c, "new")]
        for tag, r in (("base", b), ("new", n)):
            out.append(f"| {c} | {tag} | {r['particles']:.0f} | {r['rtf']:.3f} | {r['steps_per_s']:.0f} | "
                       f"{r['ms_per_step']:.2f} | " + " | ".join(f"{r[s]:.2f}" for s in STAGES) + " |")
        out.append(f"| {c} | new / base | | {n['rtf'] / b['rtf']:.2f}x | {n['steps_per_s'] / b['steps_per_s']:.2f} | "
                   f"{n['ms_per_step'] / b['ms_per_step']:.2f} | "
                   + " | ".join((f"{n[s] / b[s]:.2f}" if b[s] > 0.01 else "-") for s in STAGES) + " |")
    return "\n".join(out)


if __name__ == "__main__":
    main()
