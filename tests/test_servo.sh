#!/usr/bin/env bash
# fix wall/servo holds a given pressure within 2% on a small specimen: the
# isotropic stage of decks/calibration/triaxial.in on a 768-sphere cube with
# unbreakable bonds, 1 MPa on all six walls.
#   test_servo.sh <lmp> <decks-dir>
set -euo pipefail
lmp=$1 decks=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$lmp" -in "$decks/prep/pack.in" -var lx 0.07 -var ly 0.07 -var lz 0.07 -var ncompact 6000 -var nrelax 2000 \
  -var out cube.data -screen none -log log_pack
"$lmp" -in "$decks/calibration/triaxial.in" -var data cube.data -var params "$decks/calibration/concrete.params" \
  -var pconf 1e6 -var breakable no -var nconf 8000 -var vservo 0.2 -var strain_max 0 -screen none -log log_tri
dev=$(grep '^RESULT' log_tri | tail -n 1 | sed 's/.*confinement_deviation=\([-0-9.e+]*\).*/\1/')
awk -v d="$dev" 'BEGIN { printf "worst wall stress off the target by %.3g (limit 0.02)\n", d; exit !(d >= 0 && d < 0.02) }'
