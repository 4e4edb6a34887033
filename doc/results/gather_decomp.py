#!/usr/bin/env python3
"""The main job on 2 ranks with the target cut along or across the shot line.

    python3 doc/results/gather_decomp.py OUT.csv RUN.result ...

Each RUN.result (doc/data/decomp/) holds, for one run of the main job's deck
(decks/runway/runway.in at its defaults, the packing in place, `mpirun -np
2`; `-var decomp z` for the runs named z_*): the WALL time of the whole run
(/usr/bin/time), the processor GRID, the shot's `Loop time` line and its
section lines (min / avg / max over the ranks), and the RESULT line. The
file's name gives the row: DECOMP_N, or line_cutoff_N for the runs with the
ghost cutoff 2.5 rmax (1 + gap) in place of 4.4 rmax (1 + gap). Standard
library only.
"""
import pathlib
import re
import sys

COLS = ["decomp", "run", "grid", "wall_s", "shot_loop_s", "pair_min_s", "pair_max_s", "pair_spread",
        "bond_min_s", "bond_max_s", "comm_max_s", "dop_m"]


LABELS = {"line": "line", "z": "z", "line_nobalance": "line without fix balance",
          "line_nobalance_cutoff": "line without fix balance; ghost cutoff 2.5 rmax (1 + gap)"}


def row(path):
    name = path.stem
    decomp, run = name.rsplit("_", 1)
    if decomp not in LABELS:
        sys.exit(f"gather_decomp: {path}: the name must be one of {sorted(LABELS)} and _N")
    text = path.read_text()
    sec = {m.group(1): (float(m.group(2)), float(m.group(4)))
           for m in re.finditer(r"^(Pair|Bond|Comm) +\| +([0-9.]+) +\| +([0-9.]+) +\| +([0-9.]+)", text, re.M)}
    res = dict(kv.split("=", 1) for kv in re.search(r"^RESULT runway (.*)$", text, re.M).group(1).split())
    grid = re.search(r"^GRID (\d+) by (\d+) by (\d+)", text, re.M).groups()
    pmin, pmax = sec["Pair"]
    return {
        "decomp": LABELS[decomp], "run": run, "grid": "x".join(grid),
        "wall_s": re.search(r"^WALL ([0-9.]+)", text, re.M).group(1),
        "shot_loop_s": re.search(r"^Loop time of ([0-9.]+)", text, re.M).group(1),
        "pair_min_s": f"{pmin:.1f}", "pair_max_s": f"{pmax:.1f}", "pair_spread": f"{pmax / pmin - 1:.0%}",
        "bond_min_s": f"{sec['Bond'][0]:.1f}", "bond_max_s": f"{sec['Bond'][1]:.1f}",
        "comm_max_s": f"{sec['Comm'][1]:.1f}", "dop_m": res["dop_m"],
    }


def main(argv):
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 2
    rows = [row(pathlib.Path(p)) for p in argv[2:]]
    rows.sort(key=lambda r: (r["decomp"], r["run"]))
    with open(argv[1], "w") as out:
        out.write(",".join(COLS) + "\n")
        for r in rows:
            out.write(",".join(r[c] for c in COLS) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
