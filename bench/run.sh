#!/usr/bin/env bash
# runwaydem benchmarks (doc/performance.md records their results):
#  1. bond + pair cost on one ~50,000-sphere bonded packing, side by side in
#     this one invocation: bpm/mohr + mohr/contact, bpm/spring + pair
#     bpm/spring (same particles, same bond network, same Kn), LAMMPS's
#     shear-capable bpm/rotational + pair bpm/spring (the same Kn), and pair
#     granular (hooke + linear_history) on the packing without bonds; intact
#     (vibrating) and loaded (bonds breaking); REPEATS times each, median and
#     spread of Loop time and of the Pair/Bond/Neigh/Comm/Modify sections;
#  2. MPI scaling of bpm/mohr (1 and 2 ranks), and MPI x OpenMP: the
#     threaded styles (-sf omp) on 1 rank x 2 threads against 2 ranks x 1;
#  3. the projectile fix's share of the step on a ~10^5-sphere target;
#  4. wall time, particle count and peak memory of the example decks.
# Usage: bench/run.sh [--repeats N] [--steps N] [--side L] [--out DIR] [--only LIST]
#   --only: a comma-separated subset of styles,hybrid,projectile,decks (all by default)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
repeats=5 steps=300 side=0.33 out="$top/bench/results" only="styles hybrid projectile decks"
while [ $# -gt 0 ]; do
  case $1 in
    --repeats) repeats=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --side) side=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --only) only=${2//,/ }; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "bench/run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for s in $only; do
  case $s in styles|hybrid|projectile|decks) ;;
    *) echo "bench/run.sh: unknown section '$s' in --only (styles, hybrid, projectile, decks)" >&2; exit 2 ;;
  esac
done
lmp="$top/build/lmp"
[ -x "$lmp" ] || { echo "bench/run.sh: $lmp not built; run scripts/build.sh first" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
mkdir -p "$out"
out=$(cd "$out" && pwd)    # the cases run in a scratch folder
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
csv="$out/styles.csv"

echo "== preparing the packing (side $side m)"
"$lmp" -in "$here/in.prepare" -var side "$side" -screen none -log prep.log
natoms=$(grep '^RESULT' prep.log | sed 's/.*natoms=\([0-9]*\).*/\1/')
nbonds=$(grep '^RESULT' prep.log | sed 's/.*nbonds=\([0-9]*\).*/\1/')
echo "   $natoms spheres, $nbonds bonds"

section() { awk -v s="$1" '$1 == s && $2 == "|" {print $5}' "$2"; }
run_case() {  # run_case model load ranks repeat [threads: the /omp styles on that many threads a rank]
  local log="log_$1_$2_$3_$4_${5:-0}" omp=() bind=()
  # threads: Open MPI binds a rank to one core by default (np <= 2), which would put them all on it
  [ -n "${5:-}" ] && omp=(-sf omp -pk omp "$5") && bind=(--bind-to none)
  mpirun "${bind[@]}" -np "$3" "$lmp" -in "$here/in.case" -var DATA packing.data -var model "$1" -var load "$2" \
    -var nsteps "$steps" -screen none -log "$log" "${omp[@]}"
  local loop pair bond neigh comm modify
  loop=$(grep 'Loop time' "$log" | tail -n 1 | awk '{print $4}')
  pair=$(section Pair "$log" | tail -n 1); bond=$(section Bond "$log" | tail -n 1)
  neigh=$(section Neigh "$log" | tail -n 1); comm=$(section Comm "$log" | tail -n 1)
  modify=$(section Modify "$log" | tail -n 1)
  echo "$1,$2,$3,$4,$natoms,$nbonds,$steps,$loop,$pair,$bond,$neigh,$comm,$modify" >> "${6:-$csv.tmp}"
  printf "   %-8s %-6s np=%s #%s: loop %8.3f s (pair %.3f, bond %.3f)\n" "$1" "$2" "$3" "$4" "$loop" "$pair" "$bond"
}

section_styles() {
  echo "model,load,ranks,repeat,natoms,nbonds,steps,loop_s,pair_s,bond_s,neigh_s,comm_s,modify_s" > "$csv.tmp"
  echo "== styles, 1 rank, $repeats repeats x $steps steps"
  for r in $(seq 1 "$repeats"); do
    for model in mohr spring rotational granular; do
      for load in intact break; do run_case "$model" "$load" 1 "$r"; done
    done
  done
  echo "== MPI scaling of bpm/mohr (2 ranks)"
  for r in $(seq 1 "$repeats"); do
    for load in intact break; do run_case mohr "$load" 2 "$r"; done
  done
  mv "$csv.tmp" "$csv"
  echo "== summary (medians over $repeats repeats; ratios to bpm/spring)"
  awk -F, 'NR > 1 { key = $1 "," $2 "," $3; n[key]++; loop[key, n[key]] = $8; bond[key, n[key]] = $10;
                    pair[key, n[key]] = $9; nat[key] = $5; nb[key] = $6; st[key] = $7 }
    function med(a, k, m,   i, j, t, v) { for (i = 1; i <= m; i++) v[i] = a[k, i];
        for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
        return m % 2 ? v[(m + 1) / 2] : 0.5 * (v[m / 2] + v[m / 2 + 1]) }
    function spread(a, k, m,   i, lo, hi) { lo = 1e300; hi = -1e300;
        for (i = 1; i <= m; i++) { if (a[k, i] < lo) lo = a[k, i]; if (a[k, i] > hi) hi = a[k, i] } return hi - lo }
    END {
      printf "%-9s %-7s %2s %10s %9s %9s %9s %12s %12s %9s\n", "model", "load", "np", "loop[s]", "+-", "pair[s]", "bond[s]",
             "ns/atom-step", "ns/bond-step", "vs spring";
      for (key in n) {
        split(key, p, ","); m = n[key];
        L = med(loop, key, m); B = med(bond, key, m); P = med(pair, key, m);
        sp = "spring," p[2] "," p[3];
        ratio = (sp in n) ? sprintf("%.2f", (med(pair, key, m) + B) / (med(pair, sp, n[sp]) + med(bond, sp, n[sp]))) : "-";
        printf "%-9s %-7s %2s %10.3f %9.3f %9.3f %9.3f %12.1f %12.1f %9s\n", p[1], p[2], p[3], L, spread(loop, key, m), P, B,
               1e9 * L / (nat[key] * st[key]), 1e9 * B / (nb[key] * st[key]), ratio
      }
      if (("mohr,intact,1" in n) && ("mohr,intact,2" in n))
        printf "MPI speed-up of bpm/mohr (intact) on 2 ranks: %.2fx\n", med(loop, "mohr,intact,1", n["mohr,intact,1"]) / med(loop, "mohr,intact,2", n["mohr,intact,2"]);
      if (("mohr,break,1" in n) && ("mohr,break,2" in n))
        printf "MPI speed-up of bpm/mohr (break) on 2 ranks: %.2fx\n", med(loop, "mohr,break,1", n["mohr,break,1"]) / med(loop, "mohr,break,2", n["mohr,break,2"]);
    }' "$csv" | tee "$out/summary.txt"
  # the 1-rank rows as doc/results/performance_bench.csv takes them (doc/performance.md)
  awk 'BEGIN { print "model,load,loop_s,spread_s,pair_s,bond_s,ns_atom_step,ns_bond_step,ratio_to_spring"
               label["spring"] = "bpm/spring + pair bpm/spring"; label["mohr"] = "bpm/mohr + mohr/contact"
               label["rotational"] = "bpm/rotational + pair bpm/spring"
               label["granular"] = "pair granular hooke + linear_history (no bonds)"; nm = split("spring mohr rotational granular", order, " ") }
       $3 == 1 && ($1 in label) { row[$1, $2] = $0 }
       END { for (i = 1; i <= nm; i++) for (l = 1; l <= 2; l++) {
               load = l == 1 ? "intact" : "break"; if (!((order[i], load) in row)) continue
               split(row[order[i], load], f, " "); nb = order[i] == "granular"
               printf "%s,%s,%.3f,%.3f,%.3f,%s,%.0f,%s,%s\n", label[order[i]], load, f[4], f[5], f[6], nb ? "-" : sprintf("%.3f", f[7]),
                      f[8], nb ? "-" : sprintf("%.1f", f[9]), f[10] } }' "$out/summary.txt" > "$out/performance_bench.csv"
}

section_hybrid() {
  echo "== MPI x OpenMP of bpm/mohr: 1 rank plain, 1 rank x 2 threads (-sf omp -pk omp 2), 2 ranks x 1 (-sf omp -pk omp 1), 2 ranks plain"
  hyb="$out/hybrid.csv"
  echo "layout,load,ranks,repeat,natoms,nbonds,steps,loop_s,pair_s,bond_s,neigh_s,comm_s,modify_s" > "$hyb.tmp"
  for r in $(seq 1 "$repeats"); do
    for load in intact break; do
      run_case mohr "$load" 1 "$r" "" "$hyb.tmp"; sed -i '$ s/^mohr,/1x1,/' "$hyb.tmp"
      run_case mohr "$load" 1 "$r" 2 "$hyb.tmp"; sed -i '$ s/^mohr,/1x2 omp,/' "$hyb.tmp"
      run_case mohr "$load" 2 "$r" 1 "$hyb.tmp"; sed -i '$ s/^mohr,/2x1 omp,/' "$hyb.tmp"
      run_case mohr "$load" 2 "$r" "" "$hyb.tmp"; sed -i '$ s/^mohr,/2x1,/' "$hyb.tmp"
    done
  done
  mv "$hyb.tmp" "$hyb"
  # medians over the repeats, the table doc/results/performance_hybrid.csv takes (doc/performance.md)
  awk -F, 'NR > 1 { k = $1 "," $2; n[k]++; L[k, n[k]] = $8; P[k, n[k]] = $9; B[k, n[k]] = $10; if (!(k in seen)) { seen[k]; ord[++m] = k } }
    function med(a, k, c,   i, j, t, v) { for (i = 1; i <= c; i++) v[i] = a[k, i];
        for (i = 1; i <= c; i++) for (j = i + 1; j <= c; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
        return c % 2 ? v[(c + 1) / 2] : 0.5 * (v[c / 2] + v[c / 2 + 1]) }
    END { print "layout,load,loop_s,pair_s,bond_s,repeats,speedup"
          for (i = 1; i <= m; i++) { k = ord[i]; split(k, p, ","); ref = "1x1," p[2]
            printf "%s,%s,%.3f,%.3f,%.3f,%d,%.2fx\n", p[1], p[2], med(L, k, n[k]), med(P, k, n[k]), med(B, k, n[k]), n[k],
                   med(L, ref, n[ref]) / med(L, k, n[k]) } }' "$hyb" | tee "$out/performance_hybrid.csv"

}

section_projectile() {
  echo "== projectile share of the step (target ~10^5 spheres)"
  "$lmp" -in "$here/in.projectile_share" -screen none -log proj.log
  grep -E "^RESULT|Fix projectile .* s in|Loop time" proj.log | tee "$out/projectile.txt"
}

section_decks() {
  echo "== example decks: wall time and peak memory (2 ranks)"
  : > "$out/decks.txt"
  for deck in examples/beam/in.beam examples/projectile/in.projectile; do
    /usr/bin/time -f "%e s wall, %M kB peak RSS (one rank)" -o timing.txt \
      mpirun -np 2 "$lmp" -in "$top/$deck" -screen none -log deck.log
    n=$(grep -m1 'Loop time' deck.log | sed 's/.* with \([0-9]*\) atoms/\1/')
    echo "$deck: $n particles, $(cat timing.txt)" | tee -a "$out/decks.txt"
  done
}

for s in $only; do "section_$s"; done
echo "results in $out"
