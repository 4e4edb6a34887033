#!/usr/bin/env bash
# Restart: a run stopped halfway with a restart file (written by the periodic
# `restart` output) and continued from it matches the uninterrupted run, and
# a run writing restart files every 30 steps is the uninterrupted run to the
# last digit (positions, velocities, spins to 1e-9 of each column's scale; broken-bond
# counts by mode, bond and pair energies equal), so the bond history (r0, Xs),
# the contact history and the broken-bond counters survive the restart.
#   test_restart.sh <np> <lmp> <deck-dir> [extra -var arguments of the writing runs]
np=$1 lmp=$2 decks=$3
shift 3
extra=("$@")
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
mpirun -np "$np" "$lmp" -in "$decks/restart_build.in" -screen none -log log_full -var mode full "${extra[@]}" || { tail -20 log_full; exit 1; }
mpirun -np "$np" "$lmp" -in "$decks/restart_build.in" -screen none -log log_half -var mode half "${extra[@]}" || { tail -20 log_half; exit 1; }
[ -s half.100.restart ] || { echo "FAIL: no restart file half.100.restart"; exit 1; }
# restart files written during a run leave it as it was: LAMMPS's bond
# history fix lost the bonds' history updates after each (bond_style
# bpm/mohr marks them again), and this run parted from the full one
mpirun -np "$np" "$lmp" -in "$decks/restart_build.in" -screen none -log log_per -var mode periodic "${extra[@]}" || { tail -20 log_per; exit 1; }
[ -s per.a.restart ] && [ -s per.b.restart ] || { echo "FAIL: no periodic restart files"; exit 1; }
mpirun -np "$np" "$lmp" -in "$decks/restart_continue.in" -screen none -log log_cont || { tail -20 log_cont; exit 1; }
full=$(grep '^RESULT' log_full | tail -n 1)
cont=$(grep '^RESULT' log_cont | tail -n 1)
if grep -q 'Unused restart file' log_cont; then
  echo "FAIL: the restart left fix data unused (history dropped):"; grep -A1 'Unused restart file' log_cont; exit 1
fi
per=$(grep '^RESULT' log_per | tail -n 1)
echo "uninterrupted: $full"
echo "restarted:     $cont"
echo "with restart files every 30 steps: $per"
status=0
# the RESULT lines equal to the last digit; with RESTART_ENERGY_TOL set
# (crushing that rises with the confinement: the setup after read_restart
# recomputes the step's yield forces, equal to rounding), the counts equal
# and the energies within that relative tolerance
if [ -z "${RESTART_ENERGY_TOL:-}" ]; then
  [ "$full" = "$cont" ] || { echo "FAIL: RESULT lines differ"; status=1; }
else
  awk -v a="$full" -v b="$cont" -v tol="$RESTART_ENERGY_TOL" 'BEGIN {
      n = split(a, x, " "); split(b, y, " ");
      for (k = 1; k <= n; k++) {
        split(x[k], p, "="); split(y[k], q, "=");
        if (p[1] ~ /^e/) { d = p[2] - q[2]; if (d < 0) d = -d; s = (p[2] < 0 ? -p[2] : p[2]);
          printf "%s: %s vs %s (rel diff %.3g, limit %s)\n", p[1], p[2], q[2], (s > 0 ? d / s : d), tol;
          if (d > tol * s) bad = 1 }
        else if (x[k] != y[k]) { printf "FAIL: %s vs %s\n", x[k], y[k]; bad = 1 } }
      exit bad }' || { echo "FAIL: RESULT lines differ beyond RESTART_ENERGY_TOL"; status=1; }
fi
echo "$full" | grep -Eq 'tension=[1-9][0-9]* shear=[1-9]' || { echo "FAIL: need breakage in both modes"; status=1; }
echo "$full" | grep -Eq 'epair=[1-9]' || { echo "FAIL: no contact forces (epair = 0)"; status=1; }
# positions, velocities, spins: per column, max |a - b| over atoms relative
# to the column's max |a|, at most 1e-9
same_atoms() {  # same_atoms <dump> <dump> <what>
  awk -v what="$3" 'FNR==NR { if (FNR>9) for (k=2;k<=10;k++) { ref[FNR,k]=$k; a=($k<0?-$k:$k); if (a>amax[k]) amax[k]=a } next }
       FNR>9 { n++; for (k=2;k<=10;k++) { d=ref[FNR,k]-$k; if (d<0) d=-d; if (d>dmax[k]) dmax[k]=d } }
       END { split("x y z vx vy vz omegax omegay omegaz", name, " ");
             for (k=2;k<=10;k++) { r=(amax[k]>0 ? dmax[k]/amax[k] : dmax[k]); if (r>m) m=r;
               printf "  %-7s max |diff| %.3g (column max %.3g)\n", name[k-1], dmax[k], amax[k] }
             printf "%s: %d atoms: max diff relative to column scale %.3g (limit 1e-9)\n", what, n, m; exit (m > 1e-9 || n == 0) }' "$1" "$2"
}
same_atoms pos_full.dump pos_cont.dump "restarted" || status=1
# the broken-bond records (bond_style ... store/local, restored from the
# restart file), 'step record...' per broken bond, sorted
records() {  # records <dump>...
  cat "$@" | awk '/^ITEM: TIMESTEP/ { getline; step = $1; rec = 0; next }
       /^ITEM: ENTRIES/ { rec = 1; next } /^ITEM:/ { rec = 0; next }
       rec { print step, $0 }' | sort
}
# record by record (step, time, x, y, z, mode, fn): the same count, equal to
# 1e-9 relative, as the positions
same_records() {  # same_records <records> <records> <what>
  [ "$(wc -l < "$1")" = "$(wc -l < "$2")" ] || { echo "FAIL: $3: $(wc -l < "$1") broken-bond records against $(wc -l < "$2")"; return 1; }
  paste -d' ' "$1" "$2" | awk -v what="$3" '{ h = NF / 2; if (h != int(h) || h < 7) { print "  bad line: " $0; bad = 1; exit }
      for (k = 1; k <= h; k++) { a = $k; b = $(k + h); d = a - b; d = (d < 0 ? -d : d);
        s = (a < 0 ? -a : a) + (b < 0 ? -b : b); if (d > 1e-9 * s) { if (++n <= 5) print "  differs: " $0; bad = 1 } } }
      END { if (bad) print "FAIL: " what ": broken-bond records differ"; else print what ": " NR " broken-bond records equal (1e-9)"; exit bad }'
}
for f in brk_full.dump brk_half.dump brk_cont.dump brk_periodic.dump; do
  [ -s "$f" ] || { echo "FAIL: no broken-bond records $f"; exit 1; }
done
records brk_full.dump > rec_full
records brk_half.dump brk_cont.dump > rec_both
ncont=$(records brk_cont.dump | wc -l)
[ "$ncont" -gt 0 ] || { echo "FAIL: the continued run recorded no broken bond"; status=1; }
# the continued run's windows (steps 150, 200) and the half run's (50, 100)
same_records rec_full rec_both "half + continued ($ncont records)" || status=1
# restart files written during a run leave it as it was (before the fix in
# bond_style bpm/mohr the run writing them every 30 steps broke 3,296 bonds
# instead of 4,076): the same broken bonds, atoms to 1e-9
records brk_periodic.dump > rec_per
same_records rec_full rec_per "restart files every 30 steps" || status=1
same_atoms pos_full.dump pos_periodic.dump "restart files every 30 steps" || status=1
counts() { echo "$1" | grep -o 'broken_total=[0-9]* tension=[0-9]* shear=[0-9]*'; }
[ "$(counts "$full")" = "$(counts "$per")" ] || { echo "FAIL: restart files every 30 steps changed the broken-bond counts"; status=1; }
exit $status
