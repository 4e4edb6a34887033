"""The command line shared by the gather scripts of doc/results: OUT.csv
then one spec a run folder, each turned into a row by the script's gather();
`@FILE` reads the specs from FILE, one a line."""
import csv
import sys


def expand(specs):
    """The specs with each `@FILE` replaced by FILE's lines (one spec a line;
    blank lines and lines starting with # skipped)."""
    out = []
    for spec in specs:
        if not spec.startswith("@"):
            out.append(spec)
            continue
        try:
            lines = open(spec[1:]).read().splitlines()
        except OSError as e:
            sys.exit(f"{spec[1:]}: cannot read the specs file ({e.strerror})")
        out += [l.strip() for l in lines if l.strip() and not l.lstrip().startswith("#")]
    return out


def run(argv, doc, gather, name):
    """`name OUT.csv SPEC...`: --help prints doc; writes one row a spec; a
    spec `@FILE` stands for the specs of FILE, one a line."""
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(doc.strip())
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 2
    specs = expand(argv[2:])
    if not specs:
        sys.exit(f"{name}: no specs (an empty specs file?)")
    rows = [gather(spec) for spec in specs]
    with open(argv[1], "w", newline="") as out:
        w = csv.DictWriter(out, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    print(f"{name}: {len(rows)} rows -> {argv[1]}")
    return 0
