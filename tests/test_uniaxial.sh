#!/usr/bin/env bash
# decks/calibration/uniaxial.in on a small cube (768 spheres, 7 cm) with the
# calibrated concrete (decks/calibration/concrete_calibrated.params, made by
# dem-calibrate on a 15 cm cube): it reaches a peak and goes past it, writes
# the stress-strain CSV and the picture; its modulus and peak (dem-stress-strain)
# match the stored reference (tests/reference/uniaxial.txt, produced by these
# commands) within 5%, and lie within 30% of the calibration targets
# (E = 30 GPa, fc = 23 MPa); the file's shot rate law (c_shot_tau) does not
# reach this deck's bonds; the crushing keywords (c_crush, c_lock, c_harden)
# reach pair_coeff and a hardening without crushing is refused.
#   test_uniaxial.sh <lmp> <decks-dir> <reference>
lmp=$1 decks=$2 ref=$3
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
"$lmp" -in "$decks/prep/pack.in" -var lx 0.07 -var ly 0.07 -var lz 0.07 -var ncompact 6000 -var nrelax 2000 \
  -var out cube.data -screen none -log log_pack
"$lmp" -in "$decks/calibration/uniaxial.in" -var decks "$decks" -var data cube.data \
  -var params "$decks/calibration/concrete_calibrated.params" -var rate 0.02 -var dstrain 1e-6 -screen none -log log_uni
grep '^RESULT' log_uni
status=0
# the parameters file's shot rate law (c_shot_tau) is for the penetration
# decks only: the calibration deck's concrete bonds stay rate-independent
grep -q '^variable *c_shot_tau ' "$decks/calibration/concrete_calibrated.params" ||
  { echo "FAIL: concrete_calibrated.params has no c_shot_tau"; status=1; }
if grep -q '^bond_coeff .* rate ' log_uni || ! grep -q '^bond_coeff .* damp 0.1 0.1 *$' log_uni; then
  echo "FAIL: uniaxial.in gave the calibration's bonds a rate law: $(grep '^bond_coeff' log_uni | tail -n 1)"; status=1
else echo "calibration bonds rate-independent: $(grep '^bond_coeff' log_uni | tail -n 1)"; fi
[ -s uniaxial.csv ] && [ -s uniaxial_final.png ] || { echo "FAIL: uniaxial.csv or the picture missing"; status=1; }
line=$("$(dirname "$lmp")/dem-stress-strain" uniaxial.csv --plot curve.png | tail -n 1)
echo "$line"
[ -s curve.png ] || { echo "FAIL: no stress-strain PNG"; status=1; }
peak_Pa=$(echo "$line" | awk '{print $2 * 1e6}')
modulus_Pa=$(echo "$line" | awk '{print $4 * 1e9}')
# past the peak: the last stress is below 60% of the peak
last=$(tail -n 1 uniaxial.csv | awk '{print $2}')
awk -v l="$last" -v p="$peak_Pa" 'BEGIN { printf "peak %.4g Pa, last %.4g Pa\n", p, l; exit !(p > 0 && l < 0.6 * p) }' ||
  { echo "FAIL: the run did not go past the peak"; status=1; }
check() {    # name value reference limit
  awk -v k="$1" -v g="$2" -v r="$3" -v lim="$4" 'BEGIN { d = (g - r) / r; if (d < 0) d = -d;
      printf "%s = %.6g, reference %.6g (rel. diff %.4f, limit %s)\n", k, g, r, d, lim; exit (d > lim) }'
}
check modulus_Pa "$modulus_Pa" 30e9 0.30 || status=1
check peak_Pa "$peak_Pa" 23e6 0.30 || status=1
while read -r key val; do
  case $key in \#*|"") continue ;; esac
  case $key in
    modulus_Pa) check "$key" "$modulus_Pa" "$val" 0.05 || status=1 ;;
    peak_Pa) check "$key" "$peak_Pa" "$val" 0.05 || status=1 ;;
    *) echo "FAIL: unknown reference key $key"; status=1 ;;
  esac
done < "$ref"
# uniaxial tension of the same specimen (-var mode tension): a positive peak,
# and fc/ft inside the range concretes and bonded DEM specimens show (3-15)
"$lmp" -in "$decks/calibration/uniaxial.in" -var decks "$decks" -var data cube.data -var mode tension -var out tension.csv \
  -var params "$decks/calibration/concrete_calibrated.params" -var rate 0.02 -var dstrain 1e-6 -var image no \
  -screen none -log log_ten
ft=$(grep '^RESULT' log_ten | tail -n 1 | sed 's/.*max_stress_Pa=\([-0-9.e+]*\).*/\1/')
awk -v ft="$ft" -v fc="$peak_Pa" 'BEGIN { printf "tension: ft %.4g Pa, fc/ft %.3g (limits 3-15)\n", ft, fc / ft;
     exit !(ft > 0 && fc / ft > 3 && fc / ft < 15) }' || status=1
# rolling friction of unbonded pairs (-var c_mur): passed on to pair_coeff,
# and the modulus, set by the intact bonds, unchanged within 1%
"$lmp" -in "$decks/calibration/uniaxial.in" -var decks "$decks" -var data cube.data -var c_mur 0.3 -var out rolling.csv \
  -var params "$decks/calibration/concrete_calibrated.params" -var rate 0.02 -var dstrain 1e-6 -var image no \
  -screen none -log log_roll
grep -q '^pair_coeff .* rolling 0.3$' log_roll || { echo "FAIL: c_mur not passed to pair_coeff"; status=1; }
mod_r=$("$(dirname "$lmp")/dem-stress-strain" rolling.csv | tail -n 1 | awk '{print $4 * 1e9}')
awk -v a="$mod_r" -v b="$modulus_Pa" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d;
     printf "rolling 0.3: modulus %.4g Pa vs %.4g Pa (rel. diff %.4f, limit 0.01)\n", a, b, d; exit (d > 0.01) }' || status=1
# the crushing keywords (-var c_crush, c_lock, c_harden) reach pair_coeff
# through common/keywords.in, and a hardening without crushing is refused
# with pair_coeff's message naming the value
"$lmp" -in "$decks/calibration/uniaxial.in" -var decks "$decks" -var data cube.data -var c_crush 23e6 -var c_lock 0.1 \
  -var c_harden 30 -var params "$decks/calibration/concrete_calibrated.params" -var image no -var nmax 10 \
  -var out crush.csv -screen none -log log_crush || { echo "FAIL: uniaxial.in with c_crush/c_harden"; status=1; }
grep -q '^pair_coeff .* crush 23e6 0.1 harden 30$' log_crush && echo "crushing keywords: $(grep '^pair_coeff' log_crush | tail -n 1)" ||
  { echo "FAIL: c_crush/c_lock/c_harden did not reach pair_coeff: $(grep '^pair_coeff' log_crush | tail -n 1)"; status=1; }
if "$lmp" -in "$decks/calibration/uniaxial.in" -var decks "$decks" -var data cube.data -var c_harden 2 \
     -var params "$decks/calibration/concrete_calibrated.params" -var image no -var nmax 10 -var out harden.csv \
     -screen none -log log_harden > out_harden 2>&1; then echo "FAIL: c_harden without c_crush was accepted"; status=1
elif grep -q 'ERROR: Illegal pair_coeff mohr/contact: harden 2 needs crush sigma_c lock' log_harden out_harden; then
  echo "refused: c_harden 2 without c_crush"
else echo "FAIL: c_harden without c_crush: no message"; tail -n 3 log_harden; status=1; fi
exit $status
