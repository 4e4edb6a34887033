#!/usr/bin/env bash
# The loose sand packing and the oedometer: (1) decks/prep/pack.in with
# friction and rolling makes a periodic box at porosity 0.45 whose spheres
# touch (mean coordination above 3), where the frictionless compaction to the
# same box leaves a gas (below 2); (2) decks/calibration/oedometer.in on it
# with the sand parameters: the void ratio at p0 is the packing's 0.818, the
# stress reaches 10 MPa, the grains' crushing gives a compression index
# above 0.2 and a Casagrande yield stress between 0.5 and 10 MPa, where
# unbreakable grains (s_crush 0) compress less than a third as much; the
# same test on 2 ranks ends within 0.02 of the 1-rank void ratio at 10 MPa,
# and grains made stronger by the crushing's size effect (s_crushm 1.5 with
# s_crushd0 6 mm: 2-4 mm grains about 3.5 times stronger) compress less
# than half as much by 10 MPa, and contact friction 0.5 with the rolling
# spring 0.6 (s_rolleta: pair_coeff ... rollspring) lowers K0 at 1 MPa by
# more than 0.05; (3) the deck's refusals.
#   test_oedometer.sh <lmp> <decks-dir>
lmp=$1 decks=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
status=0
field() { grep '^RESULT' "$1" | tail -n 1 | tr ' ' '\n' | awk -F= -v k="$2" '$1 == k {print $2}'; }
box=(-var lx 0.03 -var ly 0.03 -var lz 0.03 -var dmin 0.002 -var dmax 0.004 -var porosity 0.45 -var faces periodic -var density 2700)
"$lmp" -in "$decks/prep/pack.in" "${box[@]}" -var friction 0.5 -var rolling 0.4 -var pjam 100 -var out loose.data -screen none -log log_loose
"$lmp" -in "$decks/prep/pack.in" "${box[@]}" -var out gas.data -screen none -log log_gas
grep '^pack: jammed' log_loose | tail -n 1
awk -v p="$(field log_loose porosity)" -v z="$(field log_loose coordination)" -v zg="$(field log_gas coordination)" 'BEGIN {
    printf "porosity %s; coordination: frictional %s (limit > 3), frictionless %s (limit < 2)\n", p, z, zg
    d = p - 0.45; if (d < 0) d = -d; exit !(d < 0.001 && z > 3 && zg < 2) }' ||
  { echo "FAIL: the frictional packing at porosity 0.45 is not jammed, or the measure cannot tell"; status=1; }
oedo=(-in "$decks/calibration/oedometer.in" -var decks "$decks" -var params "$decks/calibration/sand.params" -var data loose.data -var inertial 4e-3 -var chunk 200)
"$lmp" "${oedo[@]}" -var out crush.csv -screen none -log log_crush
"$lmp" "${oedo[@]}" -var s_crush 0 -var out elastic.csv -screen none -log log_elastic
mpirun -np 2 "$lmp" "${oedo[@]}" -var out crush2.csv -screen none -log log_crush2
"$lmp" "${oedo[@]}" -var s_crushm 1.5 -var s_crushd0 0.006 -var out sized.csv -screen none -log log_sized
"$lmp" "${oedo[@]}" -var s_muc 0.5 -var s_mur 0.6 -var s_rolleta 0.3 -var out spring.csv -screen none -log log_spring
grep '^RESULT' log_crush | tail -n 1
head -n 1 crush.csv | grep -q '^# vertical_stress_Pa void_ratio lateral_stress_Pa K0 vertical_strain broken_bonds' ||
  { echo "FAIL: oedometer.csv header: $(head -n 1 crush.csv)"; status=1; }
awk -v e0="$(field log_crush e_p0)" -v e10="$(field log_crush e_10MPa)" -v cc="$(field log_crush compression_index)" \
    -v py="$(field log_crush yield_stress_Pa)" -v ee10="$(field log_elastic e_10MPa)" -v ee0="$(field log_elastic e_p0)" \
    -v e10r2="$(field log_crush2 e_10MPa)" 'BEGIN {
    printf "crushing grains: e %s at p0, %s at 10 MPa, Cc %s, yield %s Pa\n", e0, e10, cc, py
    printf "unbreakable grains: e %s -> %s; 2 ranks: e %s at 10 MPa\n", ee0, ee10, e10r2
    d0 = e0 - 0.8182; if (d0 < 0) d0 = -d0; d2 = e10r2 - e10; if (d2 < 0) d2 = -d2
    exit !(d0 < 0.003 && cc > 0.2 && py > 5e5 && py < 1e7 && (ee0 - ee10) < (e0 - e10) / 3 && d2 < 0.02) }' ||
  { echo "FAIL: the oedometer curve: start, crushing, or rank count out of bounds"; status=1; }
awk -v e0="$(field log_crush e_p0)" -v e10="$(field log_crush e_10MPa)" -v es="$(field log_sized e_10MPa)" 'BEGIN {
    printf "e at 10 MPa: %s, with crushsize 0.006 1.5: %s (limit: under half the compression)\n", e10, es
    exit !(e0 - es < (e0 - e10) / 2) }' ||
  { echo "FAIL: the crushing's size effect does not make the grains stronger"; status=1; }
grep -q '^pair_coeff .* friction 0.5 rollspring 0.6 0.3 crush' log_spring ||
  { echo "FAIL: s_rolleta did not make pair_coeff ... rollspring 0.6 0.3"; status=1; }
awk -v k="$(field log_crush K0_1MPa)" -v ks="$(field log_spring K0_1MPa)" 'BEGIN {
    printf "K0 at 1 MPa: %s, with contact friction 0.5 and the rolling spring 0.6: %s (limit: 0.05 lower)\n", k, ks
    exit !(ks != "" && ks < k - 0.05) }' ||
  { echo "FAIL: the friction and rolling spring do not lower K0"; status=1; }
# refusals, each with its message
refuse() {  # refuse <expected message> <lmp arguments...>
  local msg=$1; shift
  if "$lmp" "$@" -screen none -log log_refuse > out_refuse 2>&1; then echo "FAIL: accepted: $*"; status=1; return; fi
  grep -qF -- "$msg" log_refuse out_refuse && echo "refused: $msg" || { echo "FAIL: no '$msg' for: $*"; tail -n 3 log_refuse; status=1; }
}
refuse "ERROR: oedometer.in: data = missing.data: no such file (make one with ../prep/pack.in -var faces periodic)" -var data missing.data "${oedo[@]}"
refuse "ERROR: oedometer.in: params = missing.params: no such file" -var params missing.params "${oedo[@]}"
refuse "ERROR: oedometer.in: p0 = 0 must be > 0 [Pa]" -var p0 0 "${oedo[@]}"
refuse "ERROR: oedometer.in: pmax = 5e5 must exceed 50 p0 = 1000000 [Pa]" -var pmax 5e5 "${oedo[@]}"
refuse "ERROR: oedometer.in: strain_max = 1 must lie in (0, 1)" -var strain_max 1 "${oedo[@]}"
refuse "ERROR: oedometer.in: inertial = 0 must lie in (0, 0.1]" -var inertial 0 "${oedo[@]}"
refuse "ERROR: oedometer.in: chunk = 0 must be a whole number of steps >= 1" -var chunk 0 "${oedo[@]}"
refuse "ERROR: oedometer.in: pcc = 12e6 must lie in (20 p0, pmax) = (400000, 12e6) [Pa]" -var pcc 12e6 "${oedo[@]}"
refuse "ERROR: oedometer.in: bonded = maybe: use yes or no" -var bonded maybe "${oedo[@]}"
refuse "crushsize reference diameter d0 = -1 m must be > 0" -var s_crushm 1 "${oedo[@]}"
refuse "ERROR: oedometer.in: the packing starts at a vertical stress of" -var p0 10 -var pmax 1e6 -var pcc 5e5 "${oedo[@]}"
[ "$status" = 0 ] && echo PASS
exit $status
