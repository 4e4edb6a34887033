#!/usr/bin/env bash
# fix projectile on a small bonded block (tests/decks/penetration.in):
#  1. 1, 2 and 4 ranks (split across the shot line) give the same trajectory:
#     tip position, depth, DOP and velocity every 10 steps to 1e-8 relative
#     (the contact force, most sensitive to round-off in the breaking block, is reported);
#     newton pair off (1 and 2 ranks) gives the same DOP within 0.5%;
#  2. a run restarted at mid-penetration gives the same DOP as the
#     uninterrupted run: to 1e-10 without velocity-dependent forces, and to
#     1e-4 with damping and friction (LAMMPS recomputes the forces of the first
#     step after a restart from full-step velocities, so damping differs there),
#     and to 1e-9 with them when fix restart/forces keeps the forces of the
#     restart step in the file (measured: equal to the last digit).
#   test_penetration.sh <lmp> <deck>
lmp=$1 deck=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
run() {  # run <np> <tag> [vars...]
  local np=$1 tag=$2
  shift 2
  mpirun -np "$np" "$lmp" -in "$deck" -screen none -log "log_$tag" -var tag "$tag" "$@" ||
    { tail -20 "log_$tag"; exit 1; }
}
dop() { grep '^RESULT' "log_$1" | tail -n 1 | sed 's/.*dop=\([-0-9.e+]*\).*/\1/'; }
status=0

run 1 np1
run 2 np2
run 4 np4
for t in np2 np4; do
  # columns: step, time, tip z, depth, axial velocity, contact force, DOP
  awk 'FNR==NR { if ($1 !~ /^#/) { n1++; for (k=2;k<=NF;k++) ref[n1,k]=$k } next }
       $1 !~ /^#/ { n2++; nf=NF; for (k=2;k<=NF;k++) { a=ref[n2,k]; b=$k; s=(a<0?-a:a)+(b<0?-b:b);
                    if (s>0) { d=(a-b<0?b-a:a-b)/s; if (d>m[k]) m[k]=d } } }
       END { mx = m[3]; if (m[4]>mx) mx=m[4]; if (m[7]>mx) mx=m[7];
             printf "'"$t"' vs 1 rank: %d rows; max rel diff tip z/depth/DOP %.3g (limit 1e-8), velocity %.3g (limit 1e-8), contact force %.3g\n",
                    n2, mx, m[5], m[6];
             exit (n1 != n2 || n2 < 100 || nf < 7 || mx > 1e-8 || m[5] > 1e-8) }' traj_np1.txt "traj_$t.txt" || status=1
done
d1=$(dop np1)
awk -v d="$d1" 'BEGIN { printf "DOP (1 rank) = %s m\n", d; exit (d < 0.02) }' || { echo "FAIL: no penetration"; status=1; }
run 1 np1off -var newton_pair off
run 2 np2off -var newton_pair off
for t in np1off np2off; do
  awk -v a="$d1" -v b="$(dop $t)" -v t="$t" 'BEGIN { d=(a-b)/a; if (d<0) d=-d;
      printf "%s (newton pair off): DOP %s vs %s, rel diff %.3g (limit 0.005)\n", t, b, a, d; exit (d > 0.005) }' || status=1
done

for case in "nodamp -var damp 0 -var mu 0 -var exact no 1e-10" "damped -var damp 0.1 -var mu 0.1 -var exact no 1e-4" \
            "exact -var damp 0.1 -var mu 0.1 -var exact yes 1e-9"; do
  set -- $case
  name=$1 tol=${*: -1}
  vars=("${@:2:9}")
  run 1 "full_$name" -var mode full "${vars[@]}"
  run 1 "half_$name" -var mode half "${vars[@]}"
  run 1 "cont_$name" -var mode cont "${vars[@]}"
  a=$(dop "full_$name") b=$(dop "cont_$name")
  awk -v a="$a" -v b="$b" -v t="$tol" -v n="$name" 'BEGIN { d=(a-b)/a; if (d<0) d=-d;
      printf "restart (%s): DOP uninterrupted %s, restarted %s, rel diff %.3g (limit %s)\n", n, a, b, d, t;
      exit (d > t) }' || status=1
  rm -f pen.*.restart
done
exit $status
