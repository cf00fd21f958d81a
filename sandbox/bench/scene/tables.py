#!/usr/bin/env python3
"""Rewrites the small-scene tables of docs/BENCHMARKS.md from their CSV files.

  python3 sandbox/bench/scene/tables.py [--doc docs/BENCHMARKS.md]

Blocks: <!-- BEGIN scenes_vs_base --> from docs/bench/scenes_vs_base.csv (compare.py) and
<!-- BEGIN scene_full --> from docs/bench/scene_full.csv (bench_scene --full).
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import compare  # noqa: E402
from docblock import replace_in  # noqa: E402


def scene_full(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = ["| scene | solver | work | liquid | real-time factor | steps per simulated s | ms per step | "
           "grid | density | forces | divergence | pressure | air (afterStep) | surface ms/frame | sound ms/frame |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        f = lambda k: float(r[k])
        out.append(f"| {r['scene']} | {r['solver']} | {r['config']} | {r['liquid']} | {f('real_time_factor'):.3f} | "
                   f"{f('steps_per_simulated_s'):.0f} | {f('ms_per_step'):.2f} | {f('sph.grid_ms'):.2f} | "
                   f"{f('sph.density_ms'):.2f} | {f('sph.forces_ms'):.2f} | {f('sph.divergence_ms'):.2f} | "
                   f"{f('sph.pressure_ms'):.2f} | {f('twophase.afterStep_ms'):.2f} | {f('surface_ms_per_frame'):.2f} | "
                   f"{f('sound_ms_per_frame'):.2f} |")
    return "\n".join(out)


def replace(doc, name, table):
    return replace_in(doc, name, table, "tables.py")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--doc", default="docs/BENCHMARKS.md")
    a = p.parse_args()
    with open(a.doc) as f:
        doc = f.read()
    with open("docs/bench/scenes_vs_base.csv") as f:
        rows = [{k: (v if k in ("case", "build") else float(v)) for k, v in r.items()} for r in csv.DictReader(f)]
    doc = replace(doc, "scenes_vs_base", compare.markdown(rows))
    doc = replace(doc, "scene_full", scene_full("docs/bench/scene_full.csv"))
    with open(a.doc, "w") as f:
        f.write(doc)
    print(f"rewrote the small-scene tables of {a.doc}")


if __name__ == "__main__":
    main()
