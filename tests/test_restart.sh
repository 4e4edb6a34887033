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
# the broken-bond records (bond_style ... store/local, restored from the
# restart file): the continued run's windows (steps 150, 200) equal the
# uninterrupted run's, and the half run's (50, 100) its first two
records() {  # records <dump>: 'step record...' per broken bond, sorted
  awk '/^ITEM: TIMESTEP/ { getline; step = $1; rec = 0; next }
       /^ITEM: ENTRIES/ { rec = 1; next } /^ITEM:/ { rec = 0; next }
       rec { print step, $0 }' "$1" | sort
}
for f in brk_full.dump brk_half.dump brk_cont.dump; do
  [ -s "$f" ] || { echo "FAIL: no broken-bond records $f"; exit 1; }
done
records brk_full.dump > rec_full
cat brk_half.dump brk_cont.dump > brk_both.dump
records brk_both.dump > rec_both
nfull=$(wc -l < rec_full) ncont=$(records brk_cont.dump | wc -l)
echo "broken-bond records: uninterrupted $nfull, half + continued $(wc -l < rec_both) (continued run: $ncont)"
[ "$ncont" -gt 0 ] || { echo "FAIL: the continued run recorded no broken bond"; status=1; }
# record by record (step, time, x, y, z, mode, fn): equal to 1e-9 relative, as the positions
if ! paste -d' ' rec_full rec_both | awk '{ h = NF / 2; if (h != int(h) || h < 7) { print "  bad line: " $0; bad = 1; exit }
      for (k = 1; k <= h; k++) { a = $k; b = $(k + h); d = a - b; d = (d < 0 ? -d : d);
        s = (a < 0 ? -a : a) + (b < 0 ? -b : b); if (d > 1e-9 * s) { if (++n <= 5) print "  differs: " $0; bad = 1 } } }
      END { exit bad }'; then
  echo "FAIL: broken-bond records differ"; status=1
fi
[ "$(wc -l < rec_full)" = "$(wc -l < rec_both)" ] || { echo "FAIL: the records' counts differ"; status=1; }
exit $status
