#!/usr/bin/env bash
# decks/runway/critical.sh on a stand-in lmp (tests/fixtures/mock_runway_lmp.sh,
# whose centre of mass reaches a 0.30 m slab's interface at 250 - 5 salt m/s
# and whose nose at 150 - 5 salt): the two packings' brackets hold their
# critical velocities and are at most 5 m/s wide; a second call runs nothing;
# a search stopped by a failed run resumes with only the runs it lacked; the
# bracket moves down (tip) and up (tail) when the first one misses; every
# run's RESULT in runs.csv; a surrogate's first bracket (--bracket-from)
# halves the runs; bad input refused by name.
#   test_critical.sh <critical.sh> <mock lmp> <dem-collect folder>
crit=$1 mock=$2 tools=$3
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
export PATH="$tools:$PATH" MOCK_COUNT=$work/count
set +e
status=0
fail() { echo "FAIL: $*"; status=1; }
runs() { wc -l < "$MOCK_COUNT" | tr -d ' '; }
# bracket <csv> <packing> <v_crit>: v_low < v_crit <= v_high, v_high - v_low <= 5
bracket() {
  awk -F, -v p="$2" -v v="$3" -v f="$1" '$4 == p { found = 1; ok = ($5 < v && v <= $6 && $6 - $5 <= 5)
      printf "%s packing %s: (%s, %s] m/s around %s: %s\n", f, p, $5, $6, v, ok ? "ok" : "WRONG"; exit !ok }
    END { if (!found) { print f ": no packing " p; exit 1 } }' "$1" || status=1
}
: > "$MOCK_COUNT"
"$crit" --mass 13 --slab 0.30 --out com --lmp "$mock" > com.log 2>&1 || { cat com.log; fail "the com search"; }
bracket com/critical.csv 0 250
bracket com/critical.csv 1 245
grep -q '^RESULT critical mass_kg=13 slab_thickness_m=0.30 criterion=com v_low_m_s=243.8 v_high_m_s=250.0 packings=2 dem_runs=16$' com.log ||
  fail "RESULT line: $(grep RESULT com.log)"
[ "$(runs)" = 16 ] || fail "$(runs) runs for two packings, expected 16"
[ "$(awk -F, 'NR > 1' com/runs.csv | wc -l)" = 16 ] || fail "runs.csv: $(awk -F, 'NR > 1' com/runs.csv | wc -l) rows, expected 16"
"$crit" --mass 13 --slab 0.30 --out com --lmp "$mock" > com2.log 2>&1 || fail "the repeated call"
[ "$(runs)" = 16 ] || fail "the repeated call ran $(( $(runs) - 16 )) runs, expected none"
cmp -s <(grep '^RESULT' com.log) <(grep '^RESULT' com2.log) || fail "the repeated call's RESULT differs"

# stopped at 237.5 m/s (a velocity both packings reach), then resumed
: > "$MOCK_COUNT"
MOCK_FAIL_AT=237.5 "$crit" --mass 13 --slab 0.30 --out stop --lmp "$mock" > stop.log 2>&1 && fail "a failing run did not fail the search"
grep -q "2 of 2 packings not bracketed: run the same command again to resume" stop.log || fail "no resume advice: $(tail -2 stop.log)"
n1=$(runs)
"$crit" --mass 13 --slab 0.30 --out stop --lmp "$mock" > stop2.log 2>&1 || fail "the resumed search"
[ $(( $(runs) - n1 )) = 6 ] || fail "the resumed search ran $(( $(runs) - n1 )) runs, expected 6 (237.5, 243.8, 246.9 a packing)"
cmp -s <(grep '^RESULT' com.log) <(grep '^RESULT' stop2.log) || fail "the resumed search's RESULT differs from the uninterrupted one"

# the nose: the first bracket perforates at both ends and moves down; the
# tail (0.48 m behind the nose): holds at both ends and moves up
"$crit" --mass 13 --slab 0.30 --criterion tip --bracket 180,220 --packings 1 --out tip --lmp "$mock" > tip.log 2>&1 || { cat tip.log; fail "the tip search"; }
bracket tip/critical.csv 0 150
"$crit" --mass 13 --slab 0.30 --criterion tail --packings 1 --out tail --lmp "$mock" > tail.log 2>&1 || { cat tail.log; fail "the tail search"; }
bracket tail/critical.csv 0 390
"$crit" --mass 13 --slab 0.30 --criterion tail --packings 1 --out tail6 --lmp "$mock" -- -var plength 0.6 > tail6.log 2>&1 || fail "tail, plength 0.6"
bracket tail6/critical.csv 0 450
"$crit" --mass 13 --slab 0.30 --criterion tip --bracket 100,120 --packings 1 --max-runs 4 --out few --lmp "$mock" > few.log 2>&1 && fail "--max-runs 4 was not enforced"
grep -q "packing 0: more than 4 runs" few.log || fail "max-runs message: $(tail -2 few.log)"

# the first bracket from a surrogate trained on the stand-in's depths (tip:
# 150 m/s at 0.30 m): the same brackets in 4 runs a packing, not 8
python3 - > train.csv << 'PY'
print("mass_kg,slab_thickness_m,striking_velocity_m_s,dop_m")
for m in (9, 13):
    for h in (0.2, 0.3, 0.4):
        for v in range(100, 320, 20):
            print(f"{m},{h},{v},{0.002 * v:.6g}")
PY
"$tools/dem-surrogate" train --data train.csv --ensemble 3 --no-ga --epochs 300 --train-fraction 1 --model model.json --quiet > train.log 2>&1 ||
  { cat train.log; fail "training the surrogate"; }
: > "$MOCK_COUNT"
"$crit" --mass 13 --slab 0.30 --criterion tip --bracket 100,300 --bracket-from model.json --out sur --lmp "$mock" > sur.log 2>&1 ||
  { cat sur.log; fail "the search from the surrogate's bracket"; }
bracket sur/critical.csv 0 150
bracket sur/critical.csv 1 145
[ "$(runs)" = 8 ] || fail "$(runs) runs from the surrogate's bracket, expected 8 (4 a packing)"
grep -q "the surrogate model.json: 150.[0-9] +- [0-9.]* m/s, first bracket" sur.log || fail "no surrogate bracket line: $(head -2 sur.log)"
awk -F, 'NR > 1 && !($8 > 148 && $8 < 153 && $9 > 0) { bad = 1 } END { exit bad }' sur/critical.csv ||
  fail "critical.csv's surrogate columns: $(cat sur/critical.csv)"

refused() {  # refused <message part> <arguments...>
  local want=$1 out; shift
  out=$("$crit" --lmp "$mock" "$@" 2>&1) && { fail "accepted: $*"; return; }
  echo "$out" | grep -qF -- "$want" || fail "for '$*': expected '$want', got: $out"
}
refused "--criterion nose: use tip, com or tail" --mass 13 --slab 0.3 --criterion nose --out r1
refused "--bracket 300,200 must be two velocities LO,HI with 0 < LO < HI" --mass 13 --slab 0.3 --bracket 300,200 --out r1
refused "--tol 0 must be a positive velocity" --mass 13 --slab 0.3 --tol 0 --out r1
refused "--mass '-1' must be a positive number" --mass -1 --slab 0.3 --out r1
refused "--slab '' must be a positive number" --mass 13 --out r1
refused "--packings 0 is not a positive integer" --mass 13 --slab 0.3 --packings 0 --out r1
refused "-var v0 after --: critical.sh sets it" --mass 13 --slab 0.3 --out r1 -- -var v0 200
refused "holds another search (mass=13 slab=0.30" --mass 9 --slab 0.30 --out com
refused "unknown option '--speed'" --speed 3
refused "--bracket-from nosuch.json: no such file" --mass 13 --slab 0.3 --bracket-from nosuch.json --out r2
refused "finds no critical velocity between 300 and 400 m/s" --mass 13 --slab 0.3 --criterion tip --bracket 300,400 --bracket-from model.json --out r3
[ "$status" = 0 ] && echo "PASS: critical-velocity driver"
exit "$status"
