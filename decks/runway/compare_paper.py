#!/usr/bin/env python3
"""Set a sweep's runs beside the paper's DOP for the same rows.

Usage: compare_paper.py DESIGN.csv RUNS.csv [RUNS.csv ...] > compare.csv

DESIGN.csv: the sweep's design (columns run, mass_kg, striking_velocity_m_s,
slab_thickness_m, paper_dop_m; paper_dop_m empty for rows the paper lacks),
e.g. doc/data/runway/sweep52_design.csv.
RUNS.csv: dem-collect output(s); a row is matched to the design by
(mass, velocity, slab), so runs of earlier sweeps with other folder names
join too (the first RUNS file that has a row wins).

The paper gives a DOP only; it counts as perforated where the DOP exceeds
the slab plus the projectile length (default 0.48 m, --plength): the tail
has then left the slab. The DOP error is computed only where both the
paper and the run held the projectile in the slab or sand (a perforating
run stops at the bottom of the quick deck's 0.6 m sand layer, so its DOP is
the layer's depth, not a penetration). Standard library only.
"""
import csv
import sys


def key(m, v, h):
    return (round(float(m), 6), round(float(v), 6), round(float(h), 6))


def die(msg):
    sys.stderr.write("compare_paper.py: error: " + msg + "\n")
    sys.exit(2)


def read_rows(path, need):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        die("%s: %s" % (path, e.strerror))
    cols = rows[0].keys() if rows else []
    missing = [c for c in need if c not in cols]
    if missing:
        die("%s: no rows or no column %s" % (path, ", ".join(missing)))
    for i, r in enumerate(rows, 2):
        for c in need:
            if c == "run":
                continue
            try:
                float(r[c])
            except (TypeError, ValueError):
                die("%s:%d: %s '%s' is not a number" % (path, i, c, r[c]))
    return rows


def main(argv):
    plength = 0.48
    args = []
    it = iter(argv[1:])
    for a in it:
        if a in ("-h", "--help"):
            print(__doc__.strip())
            return 0
        if a == "--plength":
            val = next(it, "")
            try:
                plength = float(val)
            except ValueError:
                die("--plength '%s' is not a number" % val)
            if plength <= 0:
                die("--plength %s must be positive" % val)
        else:
            args.append(a)
    if len(args) < 2:
        die("need DESIGN.csv and at least one RUNS.csv (see --help)")
    runs = {}
    for path in args[1:]:
        for r in read_rows(path, ["mass_kg", "striking_velocity_m_s", "slab_thickness_m", "dop_m",
                                  "perforated", "bottomed", "residual_velocity_m_s"]):
            k = key(r["mass_kg"], r["striking_velocity_m_s"], r["slab_thickness_m"])
            runs.setdefault(k, dict(r, source=path))
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["run", "mass_kg", "striking_velocity_m_s", "slab_thickness_m", "paper_dop_m",
                  "paper_perforated", "dop_m", "perforated", "bottomed", "residual_velocity_m_s",
                  "dop_error_pct", "agree", "source"])
    for d in read_rows(args[0], ["mass_kg", "striking_velocity_m_s", "slab_thickness_m", "run"]):
        m, v, h = d["mass_kg"], d["striking_velocity_m_s"], d["slab_thickness_m"]
        pd = d.get("paper_dop_m", "").strip()
        pperf = "" if pd == "" else int(float(pd) > float(h) + plength)
        r = runs.get(key(m, v, h))
        if r is None:
            out.writerow([d["run"], m, v, h, pd, pperf, "", "", "", "", "", "", ""])
            continue
        perf = int(r["perforated"])
        err = ""
        if pd != "" and perf == 0 and pperf == 0:
            err = "%.1f" % (100.0 * (float(r["dop_m"]) - float(pd)) / float(pd))
        agree = "" if pd == "" else int(perf == pperf)
        out.writerow([d["run"], m, v, h, pd, pperf, "%.3f" % float(r["dop_m"]), perf, r["bottomed"],
                      "%.1f" % float(r["residual_velocity_m_s"] or 0), err, agree, r["source"]])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
