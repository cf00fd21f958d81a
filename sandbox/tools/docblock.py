"""Rewrites a generated block of a documentation page.

A block is the text between the lines <!-- BEGIN name --> and <!-- END name -->;
the table scripts (sandbox/tools/*_table.py, sandbox/bench/*/table.py) regenerate
theirs from CSV with replace_block().
"""
import sys


def replace_in(doc, name, text, script="docblock", where="the document"):
    """doc with text (no trailing newline needed) between the markers of block name;
    exits with a message naming the block when doc has none."""
    begin, end = f"<!-- BEGIN {name} -->\n", f"<!-- END {name} -->"
    b, e = doc.find(begin), doc.find(end)
    if b < 0 or e < b:
        sys.exit(f"{script}: no block {name} in {where}")
    return doc[:b + len(begin)] + text.rstrip("\n") + "\n" + doc[e:]


def replace_block(doc_path, name, text, script="docblock"):
    """replace_in() on the file doc_path, written back."""
    with open(doc_path) as f:
        doc = f.read()
    doc = replace_in(doc, name, text, script, doc_path)
    with open(doc_path, "w") as f:
        f.write(doc)


def table_main(description, block, default_csv, default_doc, table, label):
    """The command line of a table script: --csv (rows, read as dicts) and --doc (the page);
    writes table(rows) into the page's block and says so."""
    import argparse
    import csv
    p = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--csv", default=default_csv)
    p.add_argument("--doc", default=default_doc)
    a = p.parse_args()
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    replace_block(a.doc, block, table(rows), label)
    print(f"rewrote the {label} table of {a.doc}")
