#!/usr/bin/env bash
# decks/runway/runway.in on a tiny runway (0.25 m square, 6 cm slab on 0.4 m
# of sand, 20-30 mm spheres: ~2,500 spheres; a 3 kg ogive at 100 m/s that
# perforates the slab at about 70 m/s; settled under gravity first) on
# 1 and 2 ranks: every output file written, the weight carried by the rim,
# every broken bond in the dumps, DOP and residual velocity (nose tip at the
# interface) within 5% of the stored reference (tests/reference/runway.txt, produced by this deck: rerun
# the 1-rank command and copy the RESULT fields); then contradictory or bad
# variables are refused with a message naming them; decks/prep/cut.in and
# a sand-only target (-var concrete: the sand under the concrete names) work.
#   test_runway.sh <lmp> <decks-dir> <reference>
lmp=$1 decks=$2 ref=$3
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tiny=(-var decks "$decks" -var width 0.25 -var hc 0.06 -var hs 0.4 -var dmin 0.02 -var dmax 0.03
      -var mass 3 -var v0 100 -var vref tip -var dtfac 0.1 -var packdir "$work/packs")
status=0
for np in 1 2; do
  mkdir -p "np$np"
  if [ $np = 1 ]; then run=("$lmp"); else run=(mpirun -np $np "$lmp"); fi
  (cd "np$np" && "${run[@]}" -in "$decks/runway/runway.in" "${tiny[@]}" -screen none -log log.lammps) ||
    { echo "FAIL: the deck failed on $np rank(s)"; tail -n 5 "np$np/log.lammps"; status=1; continue; }
  result=$(grep '^RESULT runway' "np$np/log.lammps" | tail -n 1)
  echo "np $np: $result"
  for f in log.lammps deceleration.txt broken_bonds.dump settle_broken_bonds.dump slice.png section.dump section.txt final.dump; do
    [ -s "np$np/$f" ] || { echo "FAIL: np $np: $f missing or empty"; status=1; }
  done
  # settled under gravity: the held rim carries the weight (within 10%)
  support=$(echo "$result" | tr ' ' '\n' | awk -F= '$1 == "settle_support" {print $2}')
  awk -v s="$support" -v np=$np 'BEGIN { printf "np %s: settle_support = %s (limit 0.9-1.1)\n", np, s; exit !(s >= 0.9 && s <= 1.1) }' ||
    { echo "FAIL: np $np: the rim does not carry the weight after settling"; status=1; }
  # every broken bond is dumped: the rows of the two dumps equal the broken
  # bonds (tension + shear) of the last thermo line on a dump step (nbrk = 500)
  rows=$(cat "np$np/settle_broken_bonds.dump" "np$np/broken_bonds.dump" | awk '/ITEM: NUMBER/ {getline; n += $1} END {print n + 0}')
  counted=$(awk '/Step +v_tms/ {on = 1; next} /^Loop time/ {on = 0}
                on && $1 ~ /^[0-9]+$/ && $1 % 500 == 0 {n = $7 + $8} END {print n + 0}' "np$np/log.lammps")
  if [ "$rows" -gt 0 ] && [ "$rows" = "$counted" ]; then echo "np $np: $rows broken bonds dumped = $counted counted"
  else echo "FAIL: np $np: $rows broken bonds dumped, $counted counted"; status=1; fi
  while read -r key val; do
    case $key in \#*|""|nocrush_*|rateoff_*) continue ;; esac
    got=$(echo "$result" | tr ' ' '\n' | awk -F= -v k="$key" '$1 == k {print $2}')
    [ -n "$got" ] || { echo "FAIL: RESULT has no $key"; status=1; continue; }
    awk -v g="$got" -v r="$val" -v k="$key" -v np=$np 'BEGIN { d = (g - r) / r; if (d < 0) d = -d;
        printf "np %s: %s = %s, reference %s (rel. diff %.4f, limit 0.05)\n", np, k, g, r, d; exit (d > 0.05) }' || status=1
  done < "$ref"
done

# the ranks' shares (target.in decomp): line, the default, cuts the target
# only along planes through the shot line (one rank along z) and never
# moves the cuts, so a second 2-rank run repeats the first to the digit;
# decomp z cuts across the line (two ranks along z) and balances the cuts
# after the ranks' times (fix balance), its DOP within 5% of the reference
grid() { grep -E 'MPI processor grid' "$1" | tail -n 1 | sed 's/^ *//'; }
grid np2/log.lammps | grep -qE '^[0-9]+ by [0-9]+ by 1 MPI' && grep -qE '^fix *bal all balance 500 1.05 shift z 10 1.05 *$' np2/log.lammps &&
  echo "decomp line: $(grid np2/log.lammps), fix balance without time weights" ||
  { echo "FAIL: decomp line did not give a grid of one rank along z, balanced by atom counts"; status=1; }
for tag in np2again np2z; do
  mkdir -p $tag
  extra=(); [ $tag = np2z ] && extra=(-var decomp z)
  (cd $tag && mpirun -np 2 "$lmp" -in "$decks/runway/runway.in" "${extra[@]}" "${tiny[@]}" -screen none -log log.lammps) ||
    { echo "FAIL: the deck failed on 2 ranks ($tag)"; tail -n 5 $tag/log.lammps; status=1; }
done
r_line=$(grep '^RESULT runway' np2/log.lammps | tail -n 1)
r_again=$(grep '^RESULT runway' np2again/log.lammps | tail -n 1)
if [ -n "$r_line" ] && [ "$r_line" = "$r_again" ]; then echo "decomp line: a second 2-rank run repeats the RESULT line"
else echo "FAIL: two 2-rank runs with decomp line part: '$r_line' against '$r_again'"; status=1; fi
if grid np2z/log.lammps | grep -q '^1 by 1 by 2 MPI' && grep -q '^fix *bal all balance 500 .* weight time 1.0' np2z/log.lammps; then
  dz=$(grep '^RESULT runway' np2z/log.lammps | tail -n 1 | tr ' ' '\n' | awk -F= '$1 == "dop_m" {print $2}')
  dr=$(awk '$1 == "dop_m" {print $2}' "$ref")
  awk -v g="$dz" -v r="$dr" 'BEGIN { d = (g - r) / r; if (d < 0) d = -d;
      printf "decomp z: 1 by 1 by 2 grid, fix balance; dop_m = %s, reference %s (rel. diff %.4f, limit 0.05)\n", g, r, d; exit (d > 0.05) }' || status=1
else echo "FAIL: decomp z did not give 1 by 1 by 2 ranks with fix balance"; status=1; fi

# -var s_crush 0: elastic sand contacts (no grain crushing), the reference's
# nocrush_ keys; -var c_tau 0: rate-independent concrete bonds (without
# concrete_calibrated.params' c_shot_tau), its rateoff_ keys; the same
# packing
grep -q '^pair_coeff *2 2 macro .* crush 10e6 0.2' np1/log.lammps || { echo "FAIL: sand.params did not give pair_coeff 2 2 ... crush 10e6 0.2"; status=1; }
grep -q '^bond_coeff *1 macro .* rate 1e-4 10$' np1/log.lammps || { echo "FAIL: concrete_calibrated.params' c_shot_tau did not give bond_coeff 1 ... rate 1e-4 10"; status=1; }
for variant in "nocrush s_crush 0" "rateoff c_tau 0"; do
  read -r tag var val0 <<< "$variant"
  mkdir -p "$tag"
  (cd "$tag" && "$lmp" -in "$decks/runway/runway.in" "${tiny[@]}" -var "$var" "$val0" -screen none -log log.lammps) ||
    { echo "FAIL: the deck failed with -var $var $val0"; tail -n 5 "$tag/log.lammps"; status=1; continue; }
  result=$(grep '^RESULT runway' "$tag/log.lammps" | tail -n 1)
  for key in dop_m residual_velocity_m_s; do
    got=$(echo "$result" | tr ' ' '\n' | awk -F= -v k="$key" '$1 == k {print $2}')
    val=$(awk -v k="${tag}_$key" '$1 == k {print $2}' "$ref")
    [ -n "$got" ] && [ -n "$val" ] || { echo "FAIL: no $key ($var $val0) or no ${tag}_$key in $ref"; status=1; continue; }
    awk -v g="$got" -v r="$val" -v k="$key" -v t="$var $val0" 'BEGIN { d = (g - r) / r; if (d < 0) d = -d;
        printf "%s: %s = %s, reference %s (rel. diff %.4f, limit 0.05)\n", t, k, g, r, d; exit (d > 0.05) }' || status=1
  done
done
grep -q '^pair_coeff *2 2 macro .* crush' nocrush/log.lammps && { echo "FAIL: s_crush 0 still gave pair_coeff ... crush"; status=1; }
grep -q '^bond_coeff *1 macro .* rate 0 10$' rateoff/log.lammps || { echo "FAIL: c_tau 0 did not reach bond_coeff 1 ... rate 0 10"; status=1; }
grep -q '^materials: concrete bonds rate tau 1e-4 s gmax 10 ' np1/log.lammps && grep -q '^materials: concrete bonds rate-independent$' rateoff/log.lammps ||
  { echo "FAIL: the log does not say which concrete bond law runs"; status=1; }
# -var c_gf (bond softening) takes the place of the shot rate law (bond_coeff
# refuses the two together)
(mkdir -p soften && cd soften && "$lmp" -in "$decks/runway/runway.in" "${tiny[@]}" -var c_gf 100 -var nsettle 500 -var nmax 500 \
   -var image no -var dumpfinal no -screen none -log log.lammps) || { echo "FAIL: the deck failed with -var c_gf 100"; tail -n 3 soften/log.lammps; status=1; }
if grep -q '^bond_coeff *1 macro .* soften 100$' soften/log.lammps && ! grep -q '^bond_coeff *1 macro .* rate' soften/log.lammps; then
  echo "c_gf 100: $(grep '^bond_coeff *1 macro' soften/log.lammps | tail -n 1)"
else echo "FAIL: -var c_gf 100 gave $(grep '^bond_coeff *1 macro' soften/log.lammps | tail -n 1)"; status=1; fi

# decks/prep/cut.in: the tiny packing without its bottom 0.2 m keeps exactly
# the spheres above (counted here from the data file: atom-ID molecule type
# diameter density x y z), and the deck runs on it
orig=$work/packs/runway_w0.25_hc0.06_hs0.4_d0.02-0.03_rel.data
"$lmp" -in "$decks/prep/cut.in" -var in "$orig" -var cut 0.2 -var out "$work/cut.data" -screen none -log cut.log ||
  { echo "FAIL: cut.in failed"; tail -n 3 cut.log; status=1; }
kept=$(awk '/^Atoms/ {on = 1; next} on && NF == 0 && n > 0 {exit} on && NF >= 8 {n++; z[n] = $8} END {
              zmin = 1e30; for (k = 1; k <= n; k++) if (z[k] < zmin) zmin = z[k]
              for (k = 1; k <= n; k++) if (z[k] >= zmin + 0.2) m++; print m + 0 }' "$orig")
got=$(grep '^RESULT cut' cut.log | tr ' ' '\n' | awk -F= '$1 == "natoms" {print $2}')
if [ -n "$got" ] && [ "$got" = "$kept" ]; then echo "cut.in: $got spheres kept = $kept above the cut"
else echo "FAIL: cut.in kept '$got' spheres, $kept lie above the cut"; status=1; fi
(mkdir -p cut && cd cut && "$lmp" -in "$decks/runway/runway.in" -var pack "$work/cut.data" -var hs 0.2 "${tiny[@]}" -screen none -log log.lammps) ||
  { echo "FAIL: runway.in on the cut packing"; tail -n 3 cut/log.lammps; status=1; }
grep -q '^RESULT runway.*sand_thickness_m=0.2 ' cut/log.lammps && echo "cut packing: $(grep '^RESULT runway' cut/log.lammps | cut -c1-90)" ||
  { echo "FAIL: no RESULT on the cut packing"; status=1; }
# a sand-only target: a concrete file that includes the deck's sand file
# (${sand}, runway.in sets it) and maps it to the concrete (c_) names; the
# slab layer (type 1) gets the sand's contact law, its rolling friction and
# an optional key set on the command line (-var s_muc) included
cat > "$work/sand_as_concrete.params" <<'EOF'
include         ${sand}
variable        c_E     index ${s_E}
variable        c_nu    index ${s_nu}
variable        c_ft    index ${s_ft}
variable        c_fc    index ${s_fc}
variable        c_mu    index ${s_mu}
variable        c_rho   index ${s_rho}
variable        c_damp  index ${s_damp}
variable        c_gap   index 0.05
if "$(is_defined(variable,s_muc))" then "variable c_muc index ${s_muc}"
if "$(is_defined(variable,s_mur))" then "variable c_mur index ${s_mur}"
if "$(is_defined(variable,s_tau))" then "variable c_tau index ${s_tau}"
if "$(is_defined(variable,s_gmax))" then "variable c_gmax index ${s_gmax}"
if "$(is_defined(variable,s_gf))" then "variable c_gf index ${s_gf}"
if "$(is_defined(variable,s_crush))" then "variable c_crush index ${s_crush}"
if "$(is_defined(variable,s_lock))" then "variable c_lock index ${s_lock}"
EOF
(mkdir -p sandonly && cd sandonly && "$lmp" -in "$decks/runway/runway.in" "${tiny[@]}" -var nsettle 500 -var nmax 500 \
   -var s_muc 0.3 -var concrete "$work/sand_as_concrete.params" -var image no -var dumpfinal no \
   -screen none -log log.lammps) ||
  { echo "FAIL: runway.in with the sand-only target"; tail -n 3 sandonly/log.lammps; status=1; }
s_coeff=$(grep '^pair_coeff *2 2 macro [-0-9.e]* [-0-9.e]* [-0-9.e]* ' sandonly/log.lammps | tail -n 1 | awk '{$2 = 1; $3 = 1; print}')
c_coeff=$(grep '^pair_coeff *1 1 macro [-0-9.e]* [-0-9.e]* [-0-9.e]* ' sandonly/log.lammps | tail -n 1 | awk '{$2 = 1; $3 = 1; print}')
if [ -n "$c_coeff" ] && [ "$c_coeff" = "$s_coeff" ] && echo "$c_coeff" | grep -q 'friction 0.3 rolling 0.1'; then echo "sand-only target: slab layer $c_coeff"
else echo "FAIL: the sand-only target gave the slab layer '$c_coeff', the sand '$s_coeff'"; status=1; fi
# refuse <deck> <regex> -var overrides...: the deck exits non-zero with an
# ERROR line matching regex (the overrides go first: the first definition of
# an index variable wins; tail_args follow them)
tail_args=()
refuse() {    # deck regex -var overrides... (the regex matched on an ERROR line, or after line_re if set)
  local in=$1 regex=$2 rc=0 hit; shift 2
  "$lmp" -in "$in" "$@" "${tail_args[@]}" -screen none -log err.log > err.out 2>&1 < /dev/null || rc=$?
  hit=$(cat err.log err.out | grep -E "${line_re:-^ERROR.*}$regex" | head -n 1 || true)
  if [ $rc -ne 0 ] && [ -n "$hit" ]; then echo "ok: $(basename "$in") $* -> $hit"
  else echo "FAIL: $(basename "$in") $* gave rc $rc without '$regex'"; tail -n 3 err.log; status=1; fi
}
cut_error() { tail_args=(); refuse "$decks/prep/cut.in" "$@"; }
cut_error "give -var in <packing> and -var out <new packing>" -var in "$orig"
cut_error "in = /nonexistent.data: no such file" -var in /nonexistent.data -var out x.data
cut_error "cut = -1 m must be positive" -var in "$orig" -var out x.data -var cut -1
cut_error "out = $work/cut.data exists \(overwrite with -var force yes\)" -var in "$orig" -var out "$work/cut.data" -var cut 0.1
cut_error "cut = 5 m leaves nothing of the [0-9.]+ m deep packing" -var in "$orig" -var out x.data -var cut 5

# bad or contradictory inputs: a clear message naming the value, non-zero exit
expect_error() { tail_args=("${tiny[@]}"); refuse "$decks/runway/runway.in" "$@"; }
expect_error "slab hc = 0.05 m is thinner than two elements" -var hc 0.05
expect_error "mass = -3 kg must be positive" -var mass -3
expect_error "v0 = 0 m/s must be positive" -var v0 0
expect_error "need 0 < dmin < dmax \(dmin = 0.03, dmax = 0.02\)" -var dmin 0.03 -var dmax 0.02
expect_error "vref = nose: use tip, com or tail" -var vref nose
expect_error "res = fine: use quick or paper" -var res fine
expect_error "movie = maybe: use yes or no" -var movie maybe
expect_error "movie_every = 15: must be a positive multiple of 10 steps" -var movie_every 15
# the resolved target the deck prints first (refused at v0 = 0, before any
# packing): the quick defaults and res paper's
resolved() { tail_args=(-var decks "$decks" -var v0 0); line_re=^ refuse "$decks/runway/runway.in" "$@"; }
resolved "runway.in: res quick: mass 13 kg, v0 0 m/s, slab 0.30 m on sand 0.60 m, width 0.50 m, d 0.015-0.030 m, dtfac 0.1"
resolved "runway.in: res paper: mass 9 kg, v0 0 m/s, slab 0.40 m on sand 6.5 m, width 1.8 m, d 0.005-0.015 m, dtfac 0.1" -var res paper -var mass 9 -var hc 0.40
expect_error "width = 0.2 m is below three calibres" -var width 0.2
expect_error "concrete parameters /nonexistent.params: no such file" -var concrete /nonexistent.params
expect_error "dmax = 0.08 m exceeds the calibre 0.076 m" -var hc 0.2 -var dmax 0.08
expect_error "hc = -1 m must be positive" -var hc -1
expect_error "hs = 0 m must be positive" -var hs 0
expect_error "sand hs = 0.05 m is thinner than three elements" -var hs 0.05
expect_error "bulge = -1 m must not be negative" -var bulge -1
expect_error "vcut = 150 m/s must lie in \(0, v0\)" -var vcut 150
expect_error "dtfac = 0.7 must lie in \(0, 0.5\]" -var dtfac 0.7
expect_error "pmu = -1 \(projectile friction\) must not be negative" -var pmu -1
expect_error "gravity = -9.8 m/s\^2 must not be negative" -var gravity -9.8
expect_error "nsettle = 0 with gravity = 9.80665 m/s\^2" -var nsettle 0
expect_error "sand parameters /nonexistent.params: no such file" -var sand /nonexistent.params
expect_error "unlock = maybe: use yes or no" -var unlock maybe
expect_error "decomp = diagonal must be auto, line or z" -var decomp diagonal
# a slab thicker than the target the packing holds
expect_error "is [0-9.]+ m deep, not hc \+ hs = 0.7 m" -var hc 0.3 -var pack "$work/packs/runway_w0.25_hc0.06_hs0.4_d0.02-0.03_rel.data"
# the parameters file's c_muc reaches pair_coeff mohr/contact's friction keyword
{ cat "$decks/calibration/concrete_calibrated.params"; echo "variable c_muc index -0.2"; } > muc.params
expect_error "pair_coeff mohr/contact: sliding friction mu_c = -0.2 must be >= 0" -var concrete "$work/muc.params"
# and its c_tau / c_gmax reach bond_coeff bpm/mohr's rate keyword
{ cat "$decks/calibration/concrete_calibrated.params"; echo "variable c_tau index 1e-5"; echo "variable c_gmax index 0.5"; } > tau.params
expect_error "bond_coeff bpm/mohr: rate gmax = 0.5 must be > 1" -var concrete "$work/tau.params"
# and its c_gf reaches the soften keyword (with c_tau too: refused as a pair)
{ cat "$decks/calibration/concrete_calibrated.params"; echo "variable c_gf index -5"; } > gf.params
expect_error "bond_coeff bpm/mohr: soften Gf = -5 J/m\^2 must be > 0" -var concrete "$work/gf.params"
{ cat "$work/tau.params"; echo "variable c_gf index 100"; } > taugf.params
expect_error "rate and soften cannot be combined" -var c_gmax 2 -var concrete "$work/taugf.params"
# graded targets: the grading variables
expect_error "core = 0.15 m needs coarse > 1 \(coarse = 1" -var core 0.15
expect_error "coarse = 2 needs a fine core" -var coarse 2
expect_error "core = 0.1 m is narrower than a calibre plus two elements \(0.136 m\)" -var core 0.1 -var coarse 2
expect_error "core = 0.2 m leaves less than two coarse elements to the half-width 0.25 m" -var width 0.5 -var core 0.2 -var coarse 2
expect_error "zgrade = 0.9 m must lie in \(0, hs = 0.4 m\]" -var width 0.6 -var core 0.15 -var coarse 1.5 -var zgrade 0.9
exit $status
