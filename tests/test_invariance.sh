#!/usr/bin/env bash
# Rank and newton invariance of bpm/mohr + mohr/contact on a bonded packing of
# about 3,100 spheres: initial forces equal to 1e-12 relative for 1, 2, 4 ranks
# and newton pair on/off; after 200 steps with breakage, positions agree to
# 1e-6 of the mean diameter and broken-bond counts within 1%; with spins and
# rolling friction, 2 ranks newton off against 1 rank, and a visible effect;
# the rolling spring on 1, 2 (newton off) and 4 ranks and 2 threads;
# the threaded styles (-sf omp -pk omp 2: bond bpm/mohr/omp, pair
# mohr/contact/omp) on 1 rank and on 2 ranks newton off, to the same limits,
# and their energy and virial tallies (global and per atom) within 1e-9.
#   test_invariance.sh <lmp> <deck>
lmp=$1 deck=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
run() {  # run <np> <newton_pair> <tag> [-var ...]
  local np=$1 nt=$2 tag=$3; shift 3
  mpirun -np "$np" "$lmp" -in "$deck" -log "log_$tag" -screen none -var newton_pair "$nt" -var tag "$tag" "$@" ||
    { tail -20 "log_$tag"; exit 1; }
}
run 1 on ref
run 1 off np1off
run 2 on np2
run 4 on np4
run 2 off np2off
run 1 on omp -sf omp -pk omp 2
run 2 off omp2off -sf omp -pk omp 2
# spinning spheres with rolling friction (pair_coeff ... rolling 0.3): the
# same on 2 ranks with newton pair off, and different from no rolling friction
run 1 on spin -var spin 2000
run 1 on roll -var spin 2000 -var rolling 0.3
run 2 off roll2off -var spin 2000 -var rolling 0.3
# the rolling spring (pair_coeff ... rollspring 0.3 0.3): its moment is 3
# more history values a contact (7), migrating with the atoms and handed to
# the partner with its sign flipped: the same on 1 rank, 2 ranks newton
# off, 4 ranks newton on and 1 rank x 2 threads, and different from model A
run 1 on rsp -var spin 2000 -var rolling 0.3 -var rolleta 0.3
run 2 off rsp2off -var spin 2000 -var rolling 0.3 -var rolleta 0.3
run 4 on rsp4 -var spin 2000 -var rolling 0.3 -var rolleta 0.3
run 1 on rspomp -var spin 2000 -var rolling 0.3 -var rolleta 0.3 -sf omp -pk omp 2
# grain crushing (pair_coeff ... crush 1e5 0.2: F_c = 10 N at d = 1 cm, far
# below the contacts' forces here): with the plastic overlap in the contact
# history (4 values that travel with migrating atoms) the same on 1 rank,
# 2 ranks newton off and 4 ranks newton on, and different from elastic
# contacts. (The sign of the partner's copy, transfer_history, is checked in
# test_bond_mohr: this deck was measured not to catch a flipped sign.)
run 1 on crush -var crush 1e5
run 2 off crush2off -var crush 1e5
run 4 on crush4 -var crush 1e5
# crushing that rises with the spheres' confinement (pair_coeff ... confine
# 2): the lagged per-atom stress travels with the atoms and to the ghosts
# (forward each step, reverse sums with newton on): the same on 1 rank, 2
# ranks newton off, 4 ranks newton on, and different from the bare crushing
run 1 on conf -var crush 1e5 -var confine 2
run 2 off conf2off -var crush 1e5 -var confine 2
run 4 on conf4 -var crush 1e5 -var confine 2
run 1 on confomp -var crush 1e5 -var confine 2 -sf omp -pk omp 2
status=0
# an /omp style without package omp: LAMMPS's refusal, by name
sed 's#^pair_style .*mohr/contact$#pair_style mohr/contact/omp#' "$deck" > noomp.in
out=$("$lmp" -in noomp.in -log none -var tag noomp 2>&1) &&
  { echo "FAIL: pair_style mohr/contact/omp ran without package omp"; status=1; }
echo "$out" | grep -q "The 'package omp' command is required for /omp styles" ||
  { echo "FAIL: no package omp refusal: $out"; status=1; }
posdiff() {  # largest coordinate difference of two position dumps (same atoms, sorted by id; 9 header lines)
  [ -s "$1" ] && [ -s "$2" ] || return 1
  awk 'FNR==NR { if (FNR>9) for (k=2;k<=4;k++) ref[FNR,k]=$k; next }
       FNR>9 { for (k=2;k<=4;k++) { d=ref[FNR,k]-$k; if (d<0) d=-d; if (d>m) m=d } }
       END { printf "%.17g\n", m }' "$1" "$2"
}
broken_ref=$(grep '^RESULT' log_ref | tail -n 1 | sed 's/.*broken_total=\([0-9.]*\).*/\1/')
echo "reference (1 rank, newton pair on): broken bonds after 200 steps = $broken_ref"
[ "${broken_ref%.*}" -gt 0 ] || { echo "FAIL: no bond broke in the reference run"; status=1; }
for t in omp omp2off confomp; do  # the threaded runs used both threaded styles
  for s in "bond_style bpm/mohr/omp" "pair mohr/contact/omp"; do
    grep -q "$s" "log_$t" || { echo "FAIL: $t: the log shows no $s"; status=1; }
  done
done
for t in np1off np2 np4 np2off omp omp2off; do
  # forces and torques at step 0 (skip the 9 header lines); relative to |a|+|b|
  awk 'FNR==NR { if (FNR>9) for (k=2;k<=7;k++) ref[FNR,k]=$k; next }
       FNR>9 { for (k=2;k<=7;k++) { a=ref[FNR,k]; b=$k; s=(a<0?-a:a)+(b<0?-b:b);
               if (s > 0) { nz++; d=(a-b<0?b-a:a-b)/s; if (d>m) m=d } } }
       END { printf "'"$t"' forces: %d non-zero components, max rel diff %.3g (limit 1e-12)\n", nz, m;
             exit (m > 1e-12 || nz < 1000) }' \
      forces_ref.dump "forces_$t.dump" || status=1
  d=$(posdiff pos_ref.dump "pos_$t.dump") || { echo "FAIL: $t: no positions"; status=1; }
  printf "%s positions after 200 steps: max diff %.3g m (limit 1e-8 m = 1e-6 d)\n" "$t" "$d"
  awk -v d="$d" 'BEGIN { exit (d > 1e-8) }' || status=1
  b=$(grep '^RESULT' "log_$t" | tail -n 1 | sed 's/.*broken_total=\([0-9.]*\).*/\1/')
  awk -v a="$broken_ref" -v b="$b" -v t="$t" 'BEGIN { d=(a-b)/a; if (d<0) d=-d;
      printf "%s broken bonds %s vs %s (rel diff %.4f)\n", t, b, a, d; exit (d > 0.01) }' || status=1
done
same() {  # same <what> <reference tag> <tag>...: positions within 1e-8 m
  local what=$1 ref=$2 t d; shift 2
  for t in "$@"; do
    d=$(posdiff "pos_$ref.dump" "pos_$t.dump") || { echo "FAIL: no $t positions"; status=1; continue; }
    printf "%s, %s: positions max diff %.3g m (limit 1e-8 m)\n" "$what" "$t" "$d"
    awk -v d="$d" 'BEGIN { exit (d > 1e-8) }' || status=1
  done
}
differs() {  # differs <what> <tag a> <tag b>: the law changed the run (positions apart by more than 1e-7 m)
  local d
  d=$(posdiff "pos_$2.dump" "pos_$3.dump") || { echo "FAIL: no $2/$3 positions"; status=1; return; }
  printf "%s: positions max diff %.3g m (must exceed 1e-7 m)\n" "$1" "$d"
  awk -v d="$d" 'BEGIN { exit !(d > 1e-7) }' || status=1
}
keywords() {  # keywords <log> <pair_coeff tail>: the deck wrote the pair_coeff line the variables ask for
  grep -q "^pair_coeff *\\* \\* macro 30e9 0.15 0.5 rolling 0 $2\$" "$1" ||
    { echo "FAIL: $1 has no pair_coeff ... $2"; status=1; }
}
tally() {  # tally <reference tag> <tag>...: energies and virials (global, per-atom sums) at step 0 and 200 within 1e-9
  local ref=$1 t; shift
  for t in "$@"; do
    paste <(grep '^TALLY' "log_$ref") <(grep '^TALLY' "log_$t") | awk -v t="$t" '
      { n++; for (k = 2; k <= 9; k++) { a = $k; b = $(k + 9); s = (a < 0 ? -a : a) + (b < 0 ? -b : b);
          d = (a - b < 0 ? b - a : a - b); if (s > 1e-300 && d / s > m) m = d / s } }
      END { printf "%s energy and virial tallies: %d lines, max rel diff %.3g (limit 1e-9)\n", t, n, m;
            exit (n != 2 || m > 1e-9) }' || status=1
  done
}
tally ref np2off omp omp2off
tally conf confomp
tally rsp rspomp
same "rolling friction" roll roll2off
differs "rolling friction vs none" spin roll
grep -q "^pair_coeff *\\* \\* macro 30e9 0.15 0.5 rollspring 0.3 0.3 *$" log_rsp ||
  { echo "FAIL: log_rsp has no pair_coeff ... rollspring 0.3 0.3"; status=1; }
same "rolling spring" rsp rsp2off rsp4 rspomp
differs "rolling spring vs model A" roll rsp
keywords log_crush "crush 1e5 0.2"
same crushing crush crush2off crush4
differs "crushing vs elastic contacts" ref crush
keywords log_conf "crush 1e5 0.2 confine 2"
same "confined crushing" conf conf2off conf4 confomp
differs "confined vs bare crushing" crush conf
exit $status
