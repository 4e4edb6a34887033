#!/usr/bin/env bash
# Energy of an elastic, undamped, unbreakable bonded block vibrating freely
# (tests/decks/energy.in, 689 spheres, 10,000 steps of 5e-9 s):
#   Ks = 0             : total energy (kinetic + rotational + bond + pair) within 1e-5 relative
#   Ks from Eq. (8)    : drift within 1e-3 relative, with the particles spinning
#   test_energy.sh <lmp> <deck>
lmp=$1 deck=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
status=0
check() {  # check <shear yes|no> <limit>
  "$lmp" -in "$deck" -screen none -log "log_$1" -var shear "$1" -var dt 5e-9 -var nsteps 10000 ||
    { tail -20 "log_$1"; exit 1; }
  # columns: Step KinEng c_erot E_bond E_pair v_etot; second run of the deck
  awk -v lim="$2" -v tag="$1" '/^ *Step/ {f=1; c++; next} /^Loop/ {f=0}
      f && c==2 { e=$6; if (!n++) { e0=e; eb0=$4 } d=(e-e0)/e0; if (d<0) d=-d; if (d>m) m=d; if ($3>er) er=$3 }
      END { printf "shear=%s: %d samples, E0 = %.6g J (bond %.3g J), max |E-E0|/E0 = %.3g (limit %s), max E_rot = %.3g J\n",
                   tag, n, e0, eb0, m, lim, er;
            bad = (n < 100 || eb0 <= 0 || m > lim);
            if (tag == "yes" && er <= 1e-3 * e0) { print "FAIL: particles do not spin"; bad = 1 }
            exit bad }' "log_$1" || status=1
}
check no 1e-5
check yes 1e-3
exit $status
