#!/usr/bin/env python3
"""Rewrites the SPH benchmark's table in docs/SPH.md from its CSV.

  ./build/sandbox/bench/sph/bench_sph --reference-seconds 2 --csv docs/bench/sph.csv
  python3 sandbox/bench/sph/table.py [--csv docs/bench/sph.csv] [--doc docs/SPH.md]

Block: <!-- BEGIN sph_bench --> ... <!-- END sph_bench -->, one row per benchmark,
solver and size, the 1- and 2-thread figures side by side.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from docblock import table_main  # noqa: E402

WHAT = {
    "neighbour_search": "neighbour search (jittered lattice), list tests as in the solver column",
    "dam_break_step": "dam-break step after 0.1 s",
    "dam_break_sim": "dam break, per simulated second",
    "reference_dam_break_sim": "the reference library's dam break (`dam_break_reference.json`), per simulated second",
}


def figure(r):
    if r is None:
        return "-"
    if r["bench"].endswith("_sim"):
        return f"{float(r['wall_s_per_sim_s']):.1f} s ({100 * float(r['avg_density_error']):.4f} %)"
    return f"{float(r['median_ms_per_step']):.2f} ms"


def table(rows):
    out = ["| what | solver | particles | neighbours | 1 thread | 2 threads |", "|---|---|---|---|---|---|"]
    keys = []
    for r in rows:
        k = (r["bench"], r["solver"], r["particles"])
        if k not in keys:
            keys.append(k)
    for k in keys:
        by = {r["threads"]: r for r in rows if (r["bench"], r["solver"], r["particles"]) == k}
        ref = by.get("2") or by.get("1")
        nb = f"{float(ref['neighbours']):.1f}" if float(ref["neighbours"] or 0) > 0 else "-"
        out.append(f"| {WHAT.get(k[0], k[0])} | {k[1] or '-'} | {k[2]} | {nb} | {figure(by.get('1'))} | "
                   f"{figure(by.get('2'))} |")
    return "\n".join(out)


def main():
    table_main(__doc__, "sph_bench", "docs/bench/sph.csv", "docs/SPH.md", table, "SPH benchmark")


if __name__ == "__main__":
    main()
