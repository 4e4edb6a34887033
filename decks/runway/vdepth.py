#!/usr/bin/env python3
"""The projectile's velocity when its tip first reaches given depths.

Usage: vdepth.py --depths D1,D2,... [--label NAME=FILE ...] FILE [FILE ...] > vdepth.csv

FILE: a run's deceleration.txt (written by decks/common/shot.in with fix
ave/time: step, time [s], tip depth [m] (fix projectile output 5), axial
velocity [m/s] (output 6), deceleration [G] (output 8)); '#' lines are
skipped. For each depth D the velocity is interpolated linearly between the
last line above D and the first line at or below it (the tip's first
arrival: a run that rebounds and comes back counts once). A depth the tip
never reaches gives an empty cell. One CSV row per file, in the order
given: file (or the NAME of --label NAME=FILE), the depth at rest (the
largest tip depth in the file), then one column per depth, v_at_D.

Compares runs at the same depth (a wider target, a deeper layer, another
packing), where their times differ. Standard library only.
"""
import csv
import sys


def die(msg):
    sys.stderr.write("vdepth.py: error: " + msg + "\n")
    sys.exit(2)


def read_history(path):
    """[(depth, velocity)] of a deceleration.txt, in file order."""
    try:
        with open(path) as f:
            lines = f.readlines()
    except OSError as e:
        die("%s: %s" % (path, e.strerror))
    out = []
    for i, line in enumerate(lines, 1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        cols = s.split()
        if len(cols) < 4:
            die("%s:%d: need 4 columns (step time depth velocity), got %d"
                % (path, i, len(cols)))
        try:
            out.append((float(cols[2]), float(cols[3])))
        except ValueError:
            die("%s:%d: depth '%s' or velocity '%s' is not a number"
                % (path, i, cols[2], cols[3]))
    if not out:
        die("%s: no data lines" % path)
    return out


def velocity_at(hist, depth):
    """Velocity when the tip first reaches depth (linear between lines)."""
    prev = None
    for d, v in hist:
        if d >= depth:
            if prev is None:  # reached at the first line
                return v
            # prev[0] < depth <= d here, so the interval is never empty
            f = (depth - prev[0]) / (d - prev[0])
            return prev[1] + f * (v - prev[1])
        prev = (d, v)
    return None


def main(argv):
    depths = None
    files = []
    it = iter(argv[1:])
    for a in it:
        if a in ("-h", "--help"):
            print(__doc__.strip())
            return 0
        if a == "--depths":
            spec = next(it, None)
            if spec is None:
                die("--depths needs a comma-separated list of depths [m]")
            try:
                depths = [float(x) for x in spec.split(",")]
            except ValueError:
                die("--depths '%s': not a comma-separated list of numbers" % spec)
            bad = [x for x in depths if x < 0]
            if bad:
                die("--depths: depth %g m is negative" % bad[0])
        elif a == "--label":
            spec = next(it, None)
            if spec is None or "=" not in spec:
                die("--label needs NAME=FILE, got '%s'" % spec)
            name, path = spec.split("=", 1)
            files.append((name, path))
        elif a.startswith("-"):
            die("unknown option '%s' (see --help)" % a)
        else:
            files.append((a, a))
    if depths is None:
        die("need --depths D1,D2,... (see --help)")
    if not files:
        die("need at least one deceleration.txt (see --help)")
    rows = []  # every file read before the first line is written
    for name, path in files:
        hist = read_history(path)
        cells = [name, "%.6g" % max(d for d, _ in hist)]
        for d in depths:
            v = velocity_at(hist, d)
            cells.append("" if v is None else "%.2f" % v)
        rows.append(cells)
    out = csv.writer(sys.stdout, lineterminator="\n")  # quotes a NAME with a comma
    out.writerow(["run", "dop_m"] + ["v_at_%g" % d for d in depths])
    out.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
