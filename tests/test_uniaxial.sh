#!/usr/bin/env bash
# decks/calibration/uniaxial.in on a small cube (768 spheres, 7 cm): it reaches
# a peak and goes past it (the run ends on the post-peak drop), writes the
# stress-strain CSV and the picture, its stress and strain at the first bond
# failure and its largest stress match the stored reference (tests/reference/uniaxial.txt, produced by the
# deck; regenerate with the command in that file) within 5%.
#   test_uniaxial.sh <lmp> <decks-dir> <reference>
set -euo pipefail
lmp=$1 decks=$2 ref=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$lmp" -in "$decks/prep/pack.in" -var lx 0.07 -var ly 0.07 -var lz 0.07 -var ncompact 6000 -var nrelax 2000 \
  -var out cube.data -screen none -log log_pack
"$lmp" -in "$decks/calibration/uniaxial.in" -var data cube.data -var params "$decks/calibration/concrete.params" \
  -screen none -log log_uni
result=$(grep '^RESULT' log_uni | tail -n 1)
echo "$result"
status=0
[ -s uniaxial.csv ] && [ -s uniaxial_final.png ] || { echo "FAIL: uniaxial.csv or the picture missing"; status=1; }
# the modulus of the rising branch from dem-stress-strain (slope 10-40% of the peak), reported
"$(dirname "$lmp")/dem-stress-strain" uniaxial.csv --plot curve.png || status=1
# past the peak: the last stress is below 60% of the peak
last=$(tail -n 1 uniaxial.csv | awk '{print $2}')
peak=$(echo "$result" | sed 's/.*max_stress_Pa=\([-0-9.e+]*\).*/\1/')
awk -v l="$last" -v p="$peak" 'BEGIN { printf "peak %.4g Pa, last %.4g Pa\n", p, l; exit !(p > 0 && l < 0.6 * p) }' ||
  { echo "FAIL: the run did not go past the peak"; status=1; }
while read -r key val; do
  case $key in \#*|"") continue ;; esac
  got=$(echo "$result" | tr ' ' '\n' | awk -F= -v k="$key" '$1 == k {print $2}')
  awk -v g="$got" -v r="$val" -v k="$key" 'BEGIN { d = (g - r) / r; if (d < 0) d = -d;
      printf "%s = %s, reference %s (rel. diff %.4f, limit 0.05)\n", k, g, r, d; exit (d > 0.05) }' || status=1
done < "$ref"
exit $status
