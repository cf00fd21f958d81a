#!/usr/bin/env python3
"""Rewrites the surface benchmark's table in docs/SURFACE.md from its CSV.

  ./build/sandbox/bench/surface/bench_surface --csv docs/bench/surface.csv
  python3 sandbox/bench/surface/table.py [--csv docs/bench/surface.csv] [--doc docs/SURFACE.md]

Block: <!-- BEGIN surface_bench --> ... <!-- END surface_bench -->, one row per shape,
particle count and resolution, the 1- and 2-thread wall times side by side.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from docblock import table_main  # noqa: E402


def table(rows):
    out = ["| shape | particles | cells per spacing | 1 thread ms | 2 threads ms | of it: field + MC | smoothing | "
           "vertices | triangles |",
           "|---|---|---|---|---|---|---|---|---|"]
    keys = []
    for r in rows:
        k = (r["shape"], r["particles"], r["cells_per_spacing"])
        if k not in keys:
            keys.append(k)
    for k in keys:
        by = {r["threads"]: r for r in rows if (r["shape"], r["particles"], r["cells_per_spacing"]) == k}
        one, two = by.get("1"), by.get("2")
        ref = two or one
        ms = lambda r: f"{float(r['median_ms']):.1f}" if r else "-"
        out.append(f"| {k[0]} | {k[1]} | {float(k[2]):g} | {ms(one)} | {ms(two)} | "
                   f"{float(ref['field_mesh_ms']):.1f} | {float(ref.get('smooth_ms', 0) or 0):.1f} | "
                   f"{ref['vertices']} | {ref['triangles']} |")
    return "\n".join(out)


def main():
    table_main(__doc__, "surface_bench", "docs/bench/surface.csv", "docs/SURFACE.md", table, "surface benchmark")


if __name__ == "__main__":
    main()
