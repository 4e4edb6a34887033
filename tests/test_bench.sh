#!/usr/bin/env bash
# bench/run.sh --only hybrid on a tiny packing: four layouts (1 rank, 1 rank x 2
# threads and 2 ranks x 1 with the /omp styles, 2 ranks plain) x two loads,
# one median row each in performance_hybrid.csv, every raw row with its
# timings; and --only refuses an unknown section.
#   test_bench.sh <bench/run.sh>
set -uo pipefail
run=$1
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
status=0
fail() { echo "FAIL: $*"; status=1; }
bash "$run" --only hybrid --repeats 1 --steps 20 --side 0.08 --out out > bench.log 2>&1 ||
  { tail -20 bench.log; fail "bench/run.sh --only hybrid"; }
for layout in "1x1" "1x2 omp" "2x1 omp" "2x1"; do
  for load in intact break; do
    grep -q "^$layout,$load,[0-9.]*,[0-9.]*,[0-9.]*,1,[0-9.]*x$" out/performance_hybrid.csv ||
      fail "no median row '$layout,$load' in performance_hybrid.csv"
  done
done
n=$(awk -F, 'NR > 1 && $8 > 0 && $10 > 0' out/hybrid.csv | wc -l)
[ "$n" = 8 ] || fail "$n raw rows with loop and bond times in hybrid.csv, expected 8"
out=$(bash "$run" --only styles,gpu 2>&1) && fail "--only gpu was not refused"
echo "$out" | grep -q "unknown section 'gpu'" || fail "refusal message: $out"
[ "$status" = 0 ] && echo "PASS: bench hybrid section, 8 rows"
exit "$status"
