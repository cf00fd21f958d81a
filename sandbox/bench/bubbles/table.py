#!/usr/bin/env python3
"""Rewrites the bubbles benchmark's table in docs/BUBBLES.md from its CSV.

  ./build/sandbox/bench/bubbles/bench_bubbles --sizes 1000,10000,100000 --threads 1,2 --sph wcsph --csv docs/bench/bubbles.csv
  python3 sandbox/bench/bubbles/table.py [--csv docs/bench/bubbles.csv] [--doc docs/BUBBLES.md]

Block: <!-- BEGIN bubbles_bench --> ... <!-- END bubbles_bench -->, one row per size, the
1- and 2-thread figures side by side.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from docblock import table_main  # noqa: E402


def table(rows):
    out = ["| air | total | bubbles | frame [ms] (1 / 2 threads) | cluster + track CPU [ms] | "
           "WCSPH step CPU [ms] | ratio |",
           "|---:|---:|---:|---:|---:|---:|---:|"]
    sizes = []
    for r in rows:
        if r["total_particles"] not in sizes:
            sizes.append(r["total_particles"])
    for n in sizes:
        by = {r["threads"]: r for r in rows if r["total_particles"] == n}
        one, two = by.get("1"), by.get("2")
        ref = one or two
        both = lambda k, fmt: " / ".join(fmt.format(float(r[k])) if r else "-" for r in (one, two))
        out.append(f"| {int(ref['air_particles']):,} | {int(n):,} | {ref['bubbles']} | {both('frame_ms', '{:.2f}')} | "
                   f"{both('cluster_track_cpu_ms', '{:.2f}')} | {both('sph_step_cpu_ms', '{:.1f}')} | "
                   f"{both('cluster_track_over_sph_cpu', '{:.3f}')} |")
    return "\n".join(out)


def main():
    table_main(__doc__, "bubbles_bench", "docs/bench/bubbles.csv", "docs/BUBBLES.md", table, "bubbles benchmark")


if __name__ == "__main__":
    main()
