"""The command line shared by the gather scripts of doc/results: OUT.csv
then one spec a run folder, each turned into a row by the script's gather()."""
import csv
import sys


def run(argv, doc, gather, name):
    """`name OUT.csv SPEC...`: --help prints doc; writes one row a spec."""
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(doc.strip())
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 2
    rows = [gather(spec) for spec in argv[2:]]
    with open(argv[1], "w", newline="") as out:
        w = csv.DictWriter(out, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    print(f"{name}: {len(rows)} rows -> {argv[1]}")
    return 0
