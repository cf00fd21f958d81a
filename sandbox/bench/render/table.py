#!/usr/bin/env python3
"""Rewrites the render benchmark's table in docs/RENDER.md from its CSV.

  ./build/sandbox/bench/render/bench_render --csv docs/bench/render.csv
  python3 sandbox/bench/render/table.py [--csv docs/bench/render.csv] [--doc docs/RENDER.md]

Block: <!-- BEGIN render_bench --> ... <!-- END render_bench -->, one row per run.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from docblock import table_main  # noqa: E402

WHAT = {
    "surface+bubbles": "surface + {bubbles} bubbles",
    "surface": "surface, no bubbles",
    "particles": "particles view, {particles} sprites",
    "both": "surface over {particles} particles",
}


def table(rows):
    out = ["| run | size | triangles | MSAA | frame wall, median [ms] | process CPU / frame [ms] |",
           "|---|---|---:|---:|---:|---:|"]
    for r in rows:
        what = WHAT.get(r["run"], r["run"]).format(bubbles=r["bubbles"], particles=r["particles"])
        tris = f"{int(r['triangles']):,}" if r["run"] != "particles" else "-"
        out.append(f"| {what} | {r['width']}x{r['height']} | {tris} | {r['samples']} | "
                   f"{float(r['median_ms']):.0f} | {float(r['process_cpu_ms']):.0f} |")
    return "\n".join(out)


def main():
    table_main(__doc__, "render_bench", "docs/bench/render.csv", "docs/RENDER.md", table, "render benchmark")


if __name__ == "__main__":
    main()
