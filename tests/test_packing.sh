#!/usr/bin/env bash
# decks/prep/pack.in: (1) the Fuller sampler on ~1.4e5 spheres gives the mass
# fraction below the median diameter within 2% of the target; (2) a small
# compacted cube (1 and 2 ranks) has the requested porosity, the same sphere
# count on both rank counts, a data file and a size histogram.
#   test_packing.sh <lmp> <deck>
set -euo pipefail
lmp=$1 deck=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
field() { grep '^RESULT' "$1" | tail -n 1 | tr ' ' '\n' | awk -F= -v k="$2" '$1 == k {print $2}'; }

"$lmp" -in "$deck" -var lx 0.2 -var ly 0.2 -var lz 0.2 -var dmin 0.003 -var dmax 0.006 \
  -var ncompact 0 -var nrelax 0 -var out sampler.data -screen none -log log_sampler
n=$(field log_sampler natoms) f=$(field log_sampler mass_fraction_below_dmed) t=$(field log_sampler fuller_target)
awk -v n="$n" -v f="$f" -v t="$t" 'BEGIN { d = (f - t) / t; if (d < 0) d = -d;
    printf "sampler: %d spheres, mass fraction below the median %.5f, Fuller %.5f (rel. diff %.4f, limit 0.02)\n", n, f, t, d;
    exit (n < 100000 || d > 0.02) }' || status=1

for np in 1 2; do
  mpirun -np "$np" "$lmp" -in "$deck" -var lx 0.07 -var ly 0.07 -var lz 0.07 -var ncompact 6000 -var nrelax 2000 \
    -var out "cube_$np.data" -var hist "hist_$np.txt" -screen none -log "log_$np"
  p=$(field "log_$np" porosity)
  awk -v p="$p" -v np="$np" 'BEGIN { printf "cube on %d rank(s): porosity %s (target 0.37)\n", np, p; d = p - 0.37;
      exit (d > 0.005 || d < -0.005) }' || status=1
  [ -s "cube_$np.data" ] && [ -s "hist_$np.txt" ] || { echo "FAIL: outputs missing"; status=1; }
done
[ "$(field log_1 natoms)" = "$(field log_2 natoms)" ] || { echo "FAIL: sphere counts differ between 1 and 2 ranks"; status=1; }
echo "cube: $(field log_1 natoms) spheres on 1 and 2 ranks"
exit $status
