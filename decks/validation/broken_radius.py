#!/usr/bin/env python3
"""Radial extent of the damage of a cylinder shot: where the broken bonds lie.

    broken_radius.py --axis X,Y [--ztop Z] [--bins R1,R2,...] broken_bonds.dump ...

Reads the decks' broken_bonds.dump (`dump local` of fix bpm/mohr's broken-bond
records: columns `time x y z mode fn`, the bond's midpoint when it broke),
keeps the bonds at or below --ztop (default: no limit; the target's top face
keeps the ejecta out), and prints one CSV row per file: the number of broken
bonds, the radii from the shot axis (X, Y) within which 50 / 90 / 95 / 99% of
them lie, and their counts between consecutive --bins radii (default 0.05 m
steps to 0.6 m). A concrete.in target of radius R has its axis at X = Y = R
and a held rim band of 1.5 dmax inside R (decks/common/target.in): a damage
zone whose r99 reaches R - 1.5 dmax is cut by the rim (doc/validation.md,
session 24).
"""
import argparse, bisect, math, sys


def radii(path, ax, ay, ztop):
    out, entries, cols, ix = [], False, None, None
    with open(path) as f:
        for line in f:
            if line.startswith('ITEM:'):
                entries = line.startswith('ITEM: ENTRIES')
                if entries:
                    cols = line.split()[2:]
                    missing = [c for c in ('x', 'y', 'z') if c not in cols]
                    if missing:
                        raise ValueError(f'{path}: ENTRIES has no column {missing[0]} ({" ".join(cols)})')
                    ix = [cols.index(c) for c in ('x', 'y', 'z')]
                continue
            if entries:
                p = line.split()
                if not p:
                    continue
                if len(p) != len(cols):
                    raise ValueError(f'{path}: entry "{line.strip()}" has {len(p)} values, not {len(cols)}')
                x, y, z = (float(p[i]) for i in ix)
                if ztop is None or z <= ztop:
                    out.append(math.hypot(x - ax, y - ay))
    if cols is None:
        raise ValueError(f'{path}: no ITEM: ENTRIES block (not a dump local file)')
    return sorted(out)


def quantile(r, q):
    """The smallest radius within which a fraction q of the bonds lie."""
    return r[max(0, math.ceil(q * len(r)) - 1)]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--axis', required=True, help='X,Y of the shot axis [m] (concrete.in: R,R)')
    ap.add_argument('--ztop', type=float, default=None, help='keep bonds at z <= ztop [m] (the top face)')
    ap.add_argument('--bins', default=','.join(f'{0.05 * i:.2f}' for i in range(13)),
                    help='comma-separated increasing radii [m] of the count bins')
    ap.add_argument('files', nargs='+')
    a = ap.parse_args(argv)
    try:
        ax, ay = (float(v) for v in a.axis.split(','))
    except ValueError:
        ap.error(f'--axis {a.axis}: give X,Y (two numbers)')
    try:
        edges = [float(v) for v in a.bins.split(',')]
    except ValueError:
        ap.error(f'--bins {a.bins}: give comma-separated numbers')
    if len(edges) < 2 or any(b <= e for e, b in zip(edges, edges[1:])) or edges[0] < 0:
        ap.error(f'--bins {a.bins}: need at least two increasing radii >= 0')
    rows = []
    for path in a.files:
        try:
            r = radii(path, ax, ay, a.ztop)
        except (OSError, ValueError) as e:
            print(f'broken_radius: {e}', file=sys.stderr)
            return 1
        if not r:
            print(f'broken_radius: {path}: no broken bond at or below ztop', file=sys.stderr)
            return 1
        counts = [bisect.bisect_left(r, b) - bisect.bisect_left(r, e) for e, b in zip(edges, edges[1:])]    # r sorted, [e, b)
        qs = ','.join(f'{quantile(r, q):.4f}' for q in (0.5, 0.9, 0.95, 0.99))
        rows.append(f'{path},{len(r)},{qs},' + ','.join(map(str, counts)))
    print('file,broken,r50_m,r90_m,r95_m,r99_m,' + ','.join(f'n_{e:g}-{b:g}' for e, b in zip(edges, edges[1:])))
    print('\n'.join(rows))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
