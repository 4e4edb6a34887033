#!/usr/bin/env python3
"""Write doc/bad_input.md: every error message of the project's styles, fixes,
commands, decks and tools, and the tests that trigger it.

    python3 tests/bad_input_table.py [--check]

Sources scanned: error->all/one(FLERR, "...") in pair_styles/ and fixes/,
'ERROR: ...' prints of the decks (decks/**/*.in), InputError("...") and CLI11
checks in tools/, fail("...") in src/ (the core's SpecError). A message counts as tested when a string literal of a test
source (tests/*.cpp, tests/*.sh, tests/CMakeLists.txt) with at least 10
literal characters occurs in it, the literal's numbers and quoted words
standing for the message's {} placeholders, and at least 2 characters of
words other than common ones (must, be, positive, ...) matching. A heuristic:
it errs on the side of listing a tested message as untested. --check writes nothing and exits 1 when
doc/bad_input.md is not what the script would write (a message added or moved since it was run).
"""
import glob, os, re, sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

def pieces(msg):
    parts = re.split(r'\{[^}]*\}|\$\{[^}]*\}|\$\([^)]*\)|"\s*\+[^+]*\+\s*"', msg)
    parts = [p.strip(" :,.'()") for p in parts]
    return sorted([p for p in parts if len(p) >= 12], key=len, reverse=True)

def sources():
    out = []
    for f in sorted(glob.glob(os.path.join(ROOT, 'pair_styles', '*.cpp')) + glob.glob(os.path.join(ROOT, 'fixes', '*.cpp'))):
        text = open(f).read()
        for m in re.finditer(r'error->(?:all|one)\(\s*FLERR\s*,\s*((?:"(?:[^"\\]|\\.)*"\s*)+)', text):
            msg = ''.join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1)))
            out.append((os.path.relpath(f, ROOT), text.count('\n', 0, m.start()) + 1, msg))
    for f in sorted(glob.glob(os.path.join(ROOT, 'decks', '**', '*.in'), recursive=True)):
        for i, line in enumerate(open(f), 1):
            m = re.search(r"print '(ERROR: [^']*)'", line)
            if m:
                out.append((os.path.relpath(f, ROOT), i, m.group(1)))
    # tools: InputError(...); the core (src/): fail(...), a SpecError the style reports
    for f in sorted(glob.glob(os.path.join(ROOT, 'tools', '*.cpp')) + glob.glob(os.path.join(ROOT, 'tools', 'lib', '*.cpp'))
                    + glob.glob(os.path.join(ROOT, 'src', '*.cpp'))):
        text = open(f).read()
        for m in re.finditer(r'(?:InputError|\bfail)\(\s*((?:[^;])*?)\)\s*;', text):
            expr = m.group(1).strip()
            lits = re.findall(r'"((?:[^"\\]|\\.)*)"', expr)
            if lits:
                msg = '{}'.join(lits)
                if not expr.startswith('"'):
                    msg = '{}' + msg
                if not expr.endswith('"'):
                    msg = msg + '{}'
                out.append((os.path.relpath(f, ROOT), text.count('\n', 0, m.start()) + 1, msg))
    for f in sorted(glob.glob(os.path.join(ROOT, 'decks', '**', '*.sh'), recursive=True)):
        for i, line in enumerate(open(f), 1):
            m = re.search(r'die "([^"]*)"', line)
            if m:
                out.append((os.path.relpath(f, ROOT), i, m.group(1)))
    return out

STOP = {'must', 'be', 'positive', 'is', 'not', 'the', 'a', 'an', 'of', 'in', 'and', 'or', 'to', 'no', 'has',
        'needs', 'need', 'at', 'least', 'for', 'with', 'than', 'below', 'above', 'lie', '=', '>', '<', '>=',
        '<=', 'error:', 'ERROR:', 'got', 'values', 'value', 'expected'}
NUMTOK = re.compile(r'-?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?')

def test_literals():
    """String literals of the test sources, regex escapes undone."""
    lits = []
    for f in glob.glob(os.path.join(ROOT, 'tests', '*.cpp')) + glob.glob(os.path.join(ROOT, 'tests', '*.sh')) + \
             [os.path.join(ROOT, 'tests', 'CMakeLists.txt')]:
        text = open(f).read()
        for m in re.finditer(r'"((?:[^"\\]|\\.)*)"' + "|'([^'\n]*)'", text):
            t = m.group(1) if m.group(1) is not None else m.group(2)
            t = re.sub(r'\\\\?([()\[\].+*?^$|{}])', r'\1', t)
            for part in [t] + (t.split('|') if '|' in t else []):
                if len(part) >= 10:
                    lits.append((os.path.basename(f), part))
    return lits

def tested_by(msg, lits):
    inst = re.sub(r'\{[^}]*\}|\$\{[^}]*\}|\$\([^)]*\)', 'V', msg)
    by = set()
    for f, t in lits:
        # word by word: a word of the literal that the message does not contain
        # stands for a placeholder (its value), the others must match as written
        parts, literal, specific = [], 0, 0
        for tok in t.split():
            if tok in inst and not NUMTOK.fullmatch(tok):
                parts.append(re.escape(tok))
                literal += len(tok)
                if tok.strip(".,:;()'") not in STOP:
                    specific += len(tok)
            else:
                parts.append(r'\S+')
        if literal >= 8 and specific >= 2 and re.search(r'\s+'.join(parts), inst):
            by.add(f)
    return sorted(by)

def main():
    lits = test_literals()
    rows, untested = [], 0
    for path, line, msg in sources():
        by = tested_by(msg, lits)
        if not by:
            untested += 1
        shown = msg.replace('|', '\\|').replace('\n', ' ')
        rows.append(f'| `{path}:{line}` | {shown} | {", ".join(by) if by else "-"} |')
    doc = ['# Bad input: every error message and the test that triggers it', '',
           'Generated by `python3 tests/bad_input_table.py` (rerun it after adding a message).',
           'A message is listed as tested when a string of a test (gtest `TEST_FAILURE`',
           'regexes, deck and CLI test patterns), its values standing for the placeholders, occurs in it. Each of these is a clear',
           'message naming the bad value, through `error->all` (LAMMPS styles), a deck\'s',
           '`print \'ERROR: ...\'` + `quit 1`, or a tool\'s non-zero exit.', '',
           f'{len(rows)} messages, {len(rows) - untested} triggered by a test, {untested} not yet.', '',
           '| where | message | tested by |', '|---|---|---|'] + rows
    text = '\n'.join(doc) + '\n'
    target = os.path.join(ROOT, 'doc', 'bad_input.md')
    if '--check' in sys.argv:    # compare only: the file must be what this script writes
        current = open(target).read() if os.path.exists(target) else ''
        if current != text:
            print('bad_input_table: doc/bad_input.md is out of date (run python3 tests/bad_input_table.py)', file=sys.stderr)
            return 1
        print(f'bad_input_table: doc/bad_input.md current: {len(rows)} messages, {untested} untested')
        return 0
    with open(target, 'w') as f:
        f.write(text)
    print(f'bad_input_table: {len(rows)} messages, {len(rows) - untested} tested, {untested} untested -> doc/bad_input.md')
    return 0

if __name__ == '__main__':
    sys.exit(main())
