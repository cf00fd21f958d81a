#!/usr/bin/env python3
"""Rewrites the spray benchmark's table in docs/RENDER.md from its CSV.

  ./build/sandbox/bench/surface/bench_spray --csv docs/bench/spray.csv
  python3 sandbox/bench/surface/spray_table.py [--csv docs/bench/spray.csv] [--doc docs/RENDER.md]

Block: <!-- BEGIN spray_bench --> ... <!-- END spray_bench -->, one row per case and diffuse
count, the 1- and 2-thread step times side by side.
"""
import argparse
import csv
import sys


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
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--csv", default="docs/bench/spray.csv")
    p.add_argument("--doc", default="docs/RENDER.md")
    a = p.parse_args()
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    with open(a.doc) as f:
        doc = f.read()
    begin, end = "<!-- BEGIN spray_bench -->\n", "<!-- END spray_bench -->"
    b, e = doc.find(begin), doc.find(end)
    if b < 0 or e < 0:
        sys.exit("spray_table.py: no block spray_bench in the document")
    doc = doc[:b + len(begin)] + table(rows) + "\n" + doc[e:]
    with open(a.doc, "w") as f:
        f.write(doc)
    print(f"rewrote the spray benchmark table of {a.doc}")


if __name__ == "__main__":
    main()
