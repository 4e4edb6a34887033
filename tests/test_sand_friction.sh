#!/usr/bin/env bash
# The calibrated sand's rolling friction (decks/calibration/sand.params,
# s_mur; decks/calibration/README.md, the sand's grain contact) reaches the
# triaxial deck and does what the calibration says: an unbonded 768-sphere
# cube at 50 kPa, loaded to 2% strain, with the shipped file and with
# -var s_mur 0. Peak friction angle sin(phi) = q / (q + 2 sigma_3): without
# rolling friction that of a dense packing of free-rolling spheres (30-45
# degrees; 39-41 measured on lattice packings, 42.9 on this shuffled cube), with
# the file's 0.1 at least 6 degrees more and below 60 (52 measured on lattice
# cubes, 57.1 on this one, 48.5 on the shuffled 2,226-sphere calibration cube);
# and a sand file's s_gf reaches bond_coeff (soften).
#   test_sand_friction.sh <lmp> <decks-dir>
lmp=$1 decks=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
"$lmp" -in "$decks/prep/pack.in" -var lx 0.07 -var ly 0.07 -var lz 0.07 -var dmin 0.006 -var dmax 0.012 \
  -var density 2350 -var faces flat -var out cube.data -screen none -log log_pack
status=0
phi() {  # phi <tag> [lmp arguments...]: peak friction angle [deg] of one test
  local tag=$1; shift
  "$lmp" -in "$decks/calibration/triaxial.in" -var decks "$decks" -var data cube.data -var params "$decks/calibration/sand.params" \
    -var bonded no -var pconf 50e3 -var nramp 10000 -var nconf 2000 -var rate 0.02 -var strain_max 0.02 -var drop -10 \
    -var out "$tag.csv" "$@" -screen none -log "log_$tag" || { echo "FAIL: triaxial.in ($tag)"; tail -n 3 "log_$tag"; return 1; }
  grep '^RESULT triaxial' "log_$tag" | tail -n 1 | tr ' ' '\n' |
    awk -F= '$1 == "q_peak_Pa" {q = $2} $1 == "pconf_Pa" {s = $2} END {
      x = q / (q + 2 * s); printf "%.2f\n", atan2(x, sqrt(1 - x * x)) * 45 / atan2(1, 1) }'
}
p0=$(phi norolling -var s_mur 0) || exit 1
p1=$(phi shipped) || exit 1
grep -q 'rolling 0.1' log_shipped || { echo "FAIL: the shipped sand.params did not give pair_coeff ... rolling 0.1"; status=1; }
awk -v a="$p0" -v b="$p1" 'BEGIN {
  printf "peak friction angle: %s deg without rolling friction (limit 30-45), %s deg with sand.params (limit > +6, < 60)\n", a, b
  exit !(a >= 30 && a <= 45 && b >= a + 6 && b < 60) }' || status=1
# a sand file's bond softening (s_gf) reaches triaxial.in's bond_coeff too
"$lmp" -in "$decks/calibration/triaxial.in" -var decks "$decks" -var data cube.data -var params "$decks/calibration/sand.params" -var s_gf 1000 \
  -var pconf 50e3 -var nramp 200 -var nconf 100 -var strain_max 1e-5 -var rate 0.02 -var out gf.csv -screen none -log log_gf ||
  { echo "FAIL: triaxial.in with s_gf"; tail -n 3 log_gf; status=1; }
grep -q '^bond_coeff .* soften 1000$' log_gf && echo "s_gf 1000 -> $(grep '^bond_coeff' log_gf | tail -n 1)" ||
  { echo "FAIL: triaxial.in did not pass s_gf on to bond_coeff"; status=1; }
exit $status
