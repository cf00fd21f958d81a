#!/usr/bin/env python3
"""Rewrites the spray benchmark's table in docs/RENDER.md from its CSV.

  ./build/sandbox/bench/surface/bench_spray --csv docs/bench/spray.csv
  python3 sandbox/bench/surface/spray_table.py [--csv docs/bench/spray.csv] [--doc docs/RENDER.md]

Block: <!-- BEGIN spray_bench --> ... <!-- END spray_bench -->, one row per case and diffuse
count, the 1- and 2-thread step times side by side.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from docblock import table_main  # noqa: E402


def table(rows):
    out = ["| case | liquid particles | diffuse particles | 1 thread ms | 2 threads ms | spawned in the step |",
           "|---|---:|---:|---:|---:|---:|"]
    keys = []
    for r in rows:
        k = (r["case"], r["liquid"], r["diffuse"])
        if k not in keys:
            keys.append(k)
    for k in keys:
        by = {r["threads"]: r for r in rows if (r["case"], r["liquid"], r["diffuse"]) == k}
        ms = lambda r: f"{float(r['step_ms']):.1f}" if r else "-"
        ref = by.get("2") or by.get("1")
        out.append(f"| {k[0]} | {k[1]} | {k[2]} | {ms(by.get('1'))} | {ms(by.get('2'))} | {ref['spawned']} |")
    return "\n".join(out)


def main():
    table_main(__doc__, "spray_bench", "docs/bench/spray.csv", "docs/RENDER.md", table, "spray benchmark")


if __name__ == "__main__":
    main()
