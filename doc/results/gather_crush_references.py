#!/usr/bin/env python3
"""Gather the quasi-static screens of several contact laws into one CSV.

    python3 doc/results/gather_crush_references.py OUT.csv 'NAME|WORKDIR' ...

Each WORKDIR is a folder of `decks/calibration/references.sh -s` (its
screen.csv: the 50 MPa triaxial peak against Richart's, the compaction's
pressure at 1% and 5% volumetric strain and its strain at 0.8 GPa); NAME
labels the row. Writes one row a folder, with the LAMMPS arguments the
folder was run with. Standard library only.
"""
import csv
import pathlib
import sys

import gather_common

COLUMNS = ["q_peak_50MPa", "q_over_richart", "p_at_1pct_MPa", "p_at_5pct_MPa", "strain_at_plock", "args"]


def gather(spec):
    try:
        name, workdir = spec.split("|", 1)
    except ValueError:
        sys.exit(f"gather_crush_references: '{spec}': expected NAME|WORKDIR")
    path = pathlib.Path(workdir) / "screen.csv"
    if not path.is_file():
        sys.exit(f"gather_crush_references: {path}: no such file (run references.sh -s -w {workdir} first)")
    rows = list(csv.DictReader(open(path)))
    if len(rows) != 1 or any(c not in rows[0] for c in COLUMNS):
        sys.exit(f"gather_crush_references: {path}: expected one row with columns {','.join(COLUMNS)}")
    row = {"variant": name}
    row.update({c: rows[0][c] for c in COLUMNS})
    return row


if __name__ == "__main__":
    sys.exit(gather_common.run(sys.argv, __doc__, gather, "gather_crush_references"))
