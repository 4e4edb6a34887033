#!/usr/bin/env python3
"""The main job in three layouts of two cores: 2 ranks, 1 rank x 2 threads, 2 ranks x 1 thread of the /omp styles.

    python3 doc/results/gather_hybrid_main.py OUT.csv RUN.result ...

Each RUN.result (doc/data/hybrid/main_*.result) holds, for one run of the
main job's deck (decks/runway/runway.in at its defaults, the packing in
place): its COMMAND, the WALL time of the whole run (/usr/bin/time), the
shot's `Loop time` line and its section lines (the average over the
ranks), and the RESULT line. Writes one row a run: the layout (from the
command), the times, the shot's milliseconds a step and atom-steps a
second, and the DOP. Standard library only.
"""
import csv
import pathlib
import re
import sys

COLS = ["layout", "command", "wall_s", "shot_loop_s", "steps", "ms_per_step", "atom_steps_per_s",
        "pair_s", "bond_s", "comm_s", "modify_s", "dop_m"]


def layout(cmd):
    ranks = re.search(r"-np (\d+)", cmd)
    threads = re.search(r"-pk omp (\d+)", cmd)
    n = ranks.group(1) if ranks else "1"
    return f"{n}x{threads.group(1)} omp" if threads else f"{n}x1"


def row(path):
    text = path.read_text()
    def field(pattern):
        m = re.search(pattern, text, re.M)
        if not m:
            sys.exit(f"gather_hybrid_main: {path}: no line matching '{pattern}'")
        return m
    cmd = field(r"^COMMAND (.*)$").group(1)
    loop = field(r"^Loop time of ([0-9.]+) on \d+ procs for (\d+) steps with (\d+) atoms")
    t, steps, atoms = float(loop.group(1)), int(loop.group(2)), int(loop.group(3))
    sec = {m.group(1): float(m.group(2)) for m in
           re.finditer(r"^(Pair|Bond|Comm|Modify) +\| +[0-9.]+ +\| +([0-9.]+) +\|", text, re.M)}
    res = dict(kv.split("=", 1) for kv in field(r"^RESULT runway (.*)$").group(1).split())
    return {"layout": layout(cmd), "command": cmd, "wall_s": field(r"^WALL ([0-9.]+)").group(1),
            "shot_loop_s": f"{t:.1f}", "steps": steps, "ms_per_step": f"{1e3 * t / steps:.2f}",
            "atom_steps_per_s": f"{atoms * steps / t / 1e6:.2f}e6",
            "pair_s": f"{sec['Pair']:.1f}", "bond_s": f"{sec['Bond']:.1f}", "comm_s": f"{sec['Comm']:.1f}",
            "modify_s": f"{sec['Modify']:.1f}", "dop_m": res["dop_m"]}


def main(argv):
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 2
    rows = [row(pathlib.Path(p)) for p in argv[2:]]
    with open(argv[1], "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLS)
        w.writeheader()
        w.writerows(rows)
    print(f"gather_hybrid_main: {len(rows)} runs -> {argv[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
