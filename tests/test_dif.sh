#!/usr/bin/env bash
# decks/calibration/dif.sh on a tiny cube at 100 /s: the table is written
# (one row a mode, the CEB-FIP and Malvar-Ross references at 100 /s for fc
# 23 MPa: 2.593 and 9.461), the shot rate law raises both strengths, the
# shear cap (-var c_gmaxs 1.3) lowers the compressive increase and leaves
# the tensile one within 15%, a second run reuses the finished runs, and
# the refusals name the bad value.
#   test_dif.sh <lmp> <decks-dir>
lmp=$1 decks=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
export PATH=$(dirname "$lmp"):$PATH
"$lmp" -in "$decks/prep/pack.in" -var lx 0.05 -var ly 0.05 -var lz 0.05 -var ncompact 6000 -var nrelax 2000 \
  -var out cube.data -screen none -log log_pack
status=0
fail() { echo "FAIL: $*"; status=1; }
bash "$decks/calibration/dif.sh" -d cube.data -r 100 -w plain > plain.txt 2>&1 || { fail "dif.sh"; tail -n 5 plain.txt; }
bash "$decks/calibration/dif.sh" -d cube.data -r 100 -w capped -- -var c_gmaxs 1.3 > capped.txt 2>&1 || { fail "dif.sh -- -var c_gmaxs 1.3"; tail -n 5 capped.txt; }
cat plain.txt capped.txt
col() { awk -F, -v m="$2" -v c="$3" '$1 == m { print $c }' "$1/dif.csv"; }
[ "$(grep -c . plain/dif.csv)" = 3 ] || fail "plain/dif.csv: $(grep -c . plain/dif.csv) lines, 3 expected"
[ "$(col plain compression 5)" = 2.5931 ] || fail "CEB-FIP reference at 100 /s: $(col plain compression 5), 2.5931 expected"
[ "$(col plain tension 5)" = 9.4612 ] || fail "Malvar-Ross reference at 100 /s: $(col plain tension 5), 9.4612 expected"
awk -v a="$(col plain compression 4)" -v b="$(col plain tension 4)" 'BEGIN { exit !(a > 1.2 && b > 1.2) }' ||
  fail "the rate law raises neither strength enough: DIF $(col plain compression 4) / $(col plain tension 4)"
awk -v a="$(col capped compression 4)" -v b="$(col plain compression 4)" 'BEGIN { exit !(a < 0.9 * b) }' ||
  fail "the shear cap does not lower the compressive DIF: $(col capped compression 4) against $(col plain compression 4)"
awk -v a="$(col capped tension 4)" -v b="$(col plain tension 4)" 'BEGIN { r = a / b; exit !(r > 0.8 && r < 1.2) }' ||
  fail "the shear cap moves the tensile DIF: $(col capped tension 4) against $(col plain tension 4)"
grep -q '^RESULT dif compression_worst=[0-9.]* tension_worst=[0-9.]* file=dif.csv$' capped.txt || fail "no RESULT dif line"
# a second run finds every run done
before=$(stat -c %Y capped/compression_100.log)
bash "$decks/calibration/dif.sh" -d cube.data -r 100 -w capped -- -var c_gmaxs 1.3 > again.txt 2>&1 || fail "rerun"
[ "$(stat -c %Y capped/compression_100.log)" = "$before" ] || fail "the finished run was run again"
# refusals
expect() {    # expect MESSAGE ARGS...
  local msg=$1; shift
  out=$(bash "$decks/calibration/dif.sh" "$@" 2>&1) && rc=0 || rc=$?
  [ $rc = 2 ] && echo "$out" | grep -qF -- "$msg" && echo "refused: $msg" || fail "dif.sh $*: exit $rc, $out"
}
expect "-r: strain rate '-5' must be a positive number" -d cube.data -r "-5"
expect "-f 0: fc must be a positive number" -d cube.data -f 0
expect "-p nofile.params: no such parameters file" -p nofile.params
expect "-d none.data: no such specimen" -d none.data
expect "unknown option '--rate'" --rate 5
[ "$status" = 0 ] && echo PASS
exit "$status"
