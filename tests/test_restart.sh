#!/usr/bin/env bash
# Restart: a run stopped halfway with a restart file (written by the periodic
# `restart` output) and continued from it matches the uninterrupted run (positions, velocities, spins to 1e-9 of each column's scale; broken-bond
# counts by mode, bond and pair energies equal), so the bond history (r0, Xs),
# the contact history and the broken-bond counters survive the restart.
#   test_restart.sh <np> <lmp> <deck-dir> [extra -var arguments of the writing runs]
set -euo pipefail
np=$1 lmp=$2 decks=$3
shift 3
extra=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
mpirun -np "$np" "$lmp" -in "$decks/restart_build.in" -screen none -log log_full -var mode full "${extra[@]}" || { tail -20 log_full; exit 1; }
mpirun -np "$np" "$lmp" -in "$decks/restart_build.in" -screen none -log log_half -var mode half "${extra[@]}" || { tail -20 log_half; exit 1; }
[ -s half.100.restart ] || { echo "FAIL: no restart file half.100.restart"; exit 1; }
mpirun -np "$np" "$lmp" -in "$decks/restart_continue.in" -screen none -log log_cont || { tail -20 log_cont; exit 1; }
full=$(grep '^RESULT' log_full | tail -n 1)
cont=$(grep '^RESULT' log_cont | tail -n 1)
if grep -q 'Unused restart file' log_cont; then
  echo "FAIL: the restart left fix data unused (history dropped):"; grep -A1 'Unused restart file' log_cont; exit 1
fi
echo "uninterrupted: $full"
echo "restarted:     $cont"
status=0
[ "$full" = "$cont" ] || { echo "FAIL: RESULT lines differ"; status=1; }
echo "$full" | grep -Eq 'tension=[1-9][0-9]* shear=[1-9]' || { echo "FAIL: need breakage in both modes"; status=1; }
echo "$full" | grep -Eq 'epair=[1-9]' || { echo "FAIL: no contact forces (epair = 0)"; status=1; }
# per column: max |a - b| over atoms, relative to the column's max |a|
awk 'FNR==NR { if (FNR>9) for (k=2;k<=10;k++) { ref[FNR,k]=$k; a=($k<0?-$k:$k); if (a>amax[k]) amax[k]=a } next }
     FNR>9 { n++; for (k=2;k<=10;k++) { d=ref[FNR,k]-$k; if (d<0) d=-d; if (d>dmax[k]) dmax[k]=d } }
     END { split("x y z vx vy vz omegax omegay omegaz", name, " ");
           for (k=2;k<=10;k++) { r=(amax[k]>0 ? dmax[k]/amax[k] : dmax[k]); if (r>m) m=r;
             printf "  %-7s max |diff| %.3g (column max %.3g)\n", name[k-1], dmax[k], amax[k] }
           printf "%d atoms: max diff relative to column scale %.3g (limit 1e-9)\n", n, m; exit (m > 1e-9 || n == 0) }' \
    pos_full.dump pos_cont.dump || status=1
exit $status
