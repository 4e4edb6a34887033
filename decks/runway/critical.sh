#!/usr/bin/env bash
# runwaydem critical-velocity driver: for one projectile mass and slab, the
# striking velocity that just perforates the slab, located on the DEM by
# bracketing and bisection of runway.in runs, on several packings (-var salt
# 0, 1, ...) side by side so that the packing scatter is part of the answer.
# One folder a run; a stopped search resumes (finished runs, marked by their
# DONE file, are not redone, and the same runs give the same next velocity).
# decks/runway/README.md.
#
#   critical.sh --mass KG --slab M [--criterion tip|com|tail] [--bracket LO,HI] [--tol DV]
#               [--bracket-from MODEL] [--packings N] [--max-runs N] [--out DIR] [--np R]
#               [--jobs N] [--lmp PATH] [-- -var NAME VALUE ...]
#
#   --criterion  the point of the body that must reach the concrete/sand interface
#                for a run to count as perforating, as dem-surrogate critical:
#                tip (dop_m >= slab), com (com_depth_m >= slab; the default: the
#                charge at the interface), tail (dop_m - plength >= slab)
#   --bracket    the first two velocities [m/s] (default 150,350); a bracket that
#                does not hold the critical velocity is moved by its width
#   --bracket-from  the first bracket from a surrogate of the DOP (a dem-surrogate
#                model, e.g. trained on earlier runs' runs.csv): the critical
#                velocity its ensemble finds between the --bracket velocities,
#                mean +- 2 standard deviations (at least +- tol / 2); recorded in
#                critical.csv (surrogate_m_s, surrogate_sd_m_s)
#   --tol        bisect until v_high - v_low <= DV (default 5 m/s)
#   --packings   N packings, salt 0 .. N-1, each searched on its own (default 2)
#   --max-runs   runs a packing may take (default 16)
#   --out        DIR/p<salt>/v<V>/ one run, DIR/packs/ the packings,
#                DIR/critical.csv the brackets, DIR/runs.csv every run (default critical)
#   --np         MPI ranks a run (default 1: plain lmp); --jobs packings side by
#                side (default cores / np)
#   --lmp        LAMMPS with the runwaydem styles (default: build/lmp of this tree, else lmp)
#   after --     arguments for every run (e.g. -var width 1.0 -var hs 1.5)
# Last line: RESULT critical mass_kg= slab_thickness_m= criterion= v_low_m_s= v_high_m_s=
#            packings= dem_runs=   (the range over the packings' brackets)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
decks=$(cd "$here/.." && pwd)
mass="" slab="" criterion=com bracket=150,350 tol=5 npack=2 maxruns=16 out=critical np=1 jobs=0 model=""
lmp=$decks/../build/lmp
[ -x "$lmp" ] || lmp=lmp
die() { echo "critical.sh: error: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --mass) mass=${2:?}; shift 2 ;;
    --slab) slab=${2:?}; shift 2 ;;
    --criterion) criterion=${2:?}; shift 2 ;;
    --bracket) bracket=${2:?}; shift 2 ;;
    --bracket-from) model=${2:?}; shift 2 ;;
    --tol) tol=${2:?}; shift 2 ;;
    --packings) npack=${2:?}; shift 2 ;;
    --max-runs) maxruns=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --np) np=${2:?}; shift 2 ;;
    --jobs) jobs=${2:?}; shift 2 ;;
    --lmp) lmp=${2:?}; shift 2 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    --) shift; break ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done
extra=("$@")
positive() { [[ $1 =~ ^[0-9]+([.][0-9]+)?$ ]] && awk -v x="$1" 'BEGIN { exit !(x > 0) }'; }
[ -n "$mass" ] && positive "$mass" || die "--mass '$mass' must be a positive number [kg]"
[ -n "$slab" ] && positive "$slab" || die "--slab '$slab' must be a positive number [m]"
case $criterion in tip|com|tail) ;; *) die "--criterion $criterion: use tip, com or tail" ;; esac
IFS=, read -r vlo vhi <<< "$bracket"
positive "${vlo:-x}" && positive "${vhi:-x}" && awk -v a="$vlo" -v b="$vhi" 'BEGIN { exit !(a < b) }' ||
  die "--bracket $bracket must be two velocities LO,HI with 0 < LO < HI [m/s]"
positive "$tol" || die "--tol $tol must be a positive velocity [m/s]"
[[ $npack =~ ^[1-9][0-9]*$ ]] || die "--packings $npack is not a positive integer"
[[ $maxruns =~ ^[1-9][0-9]*$ ]] || die "--max-runs $maxruns is not a positive integer"
[[ $np =~ ^[1-9][0-9]*$ ]] || die "--np $np is not a positive integer"
[[ $jobs =~ ^[0-9]+$ ]] || die "--jobs $jobs is not a non-negative integer"
for ((i = 0; i + 1 < ${#extra[@]}; i++)); do
  [ "${extra[i]}" = -var ] || continue
  case ${extra[i+1]} in mass|v0|hc|salt|packdir|outdir) die "-var ${extra[i+1]} after --: critical.sh sets it" ;; esac
done
# the body length for the tail criterion: the deck's default unless given after --
plength=0.48
for ((i = 0; i + 2 < ${#extra[@]}; i++)); do
  [ "${extra[i]}" = -var ] && [ "${extra[i+1]}" = plength ] && plength=${extra[i+2]}
done
ncores=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc 2>/dev/null || echo 1)
[ "$jobs" -gt 0 ] || jobs=$(( ncores / np > 0 ? ncores / np : 1 ))
lmpbin=$(command -v "$lmp") || die "--lmp $lmp: not found"
tool() { local t; t=$(dirname "$lmpbin")/$1; [ -x "$t" ] || t=$(command -v "$1" || true); echo "$t"; }
collect=$(tool dem-collect)
if [ -n "$model" ]; then
  [ -f "$model" ] || die "--bracket-from $model: no such file"
  surrogate=$(tool dem-surrogate)
  [ -n "$surrogate" ] || die "--bracket-from needs dem-surrogate (next to $lmpbin or on PATH)"
fi
export OMPI_ALLOW_RUN_AS_ROOT=${OMPI_ALLOW_RUN_AS_ROOT:-1} OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}
mkdir -p "$out/packs"
out=$(cd "$out" && pwd)
# a search folder holds one case: refuse to mix another one into it
setup="mass=$mass slab=$slab criterion=$criterion plength=$plength model=$model extra=${extra[*]:-}"
if [ -f "$out/case.txt" ] && [ "$(cat "$out/case.txt")" != "$setup" ]; then
  die "$out holds another search ($(cat "$out/case.txt")): use another --out"
fi
echo "$setup" > "$out/case.txt"

# the surrogate's first bracket: its ensemble's critical velocity, mean +- 2 sd
smean="" ssd=""
if [ -n "$model" ]; then
  "$surrogate" critical --model "$model" --criterion "$criterion" --masses "$mass" --slabs "$slab" \
    --vmin "$vlo" --vmax "$vhi" --length "$plength" --csv "$out/surrogate.csv" --force > "$out/surrogate.txt" 2>&1 ||
    die "dem-surrogate critical on $model failed (see $out/surrogate.txt)"
  read -r smean ssd < <(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    NR == 2 { m = $c["members_mean_m_s"]; s = $c["members_sd_m_s"]
              if (m == "nan") { m = $c["v_critical_root_m_s"]; s = 0 }
              print m, s }' "$out/surrogate.csv")
  [ -n "$smean" ] && [ "$smean" != nan ] ||
    die "the surrogate $model finds no critical velocity between $vlo and $vhi m/s (see $out/surrogate.txt): widen --bracket"
  read -r vlo vhi < <(awk -v m="$smean" -v s="$ssd" -v t="$tol" 'BEGIN { h = 2 * s; if (h < t / 2) h = t / 2
    lo = m - h; if (lo < 0.1) lo = 0.1; printf "%.1f %.1f\n", lo, m + h }')
  echo "critical.sh: the surrogate $model: $(printf %.1f "$smean") +- $(printf %.1f "$ssd") m/s, first bracket $vlo-$vhi m/s"
fi

launch() { if [ "$np" -gt 1 ]; then echo mpirun -np "$np" "$lmpbin"; else echo "$lmpbin"; fi; }
vfmt() { awk -v v="$1" 'BEGIN { printf "%.1f", v }'; }

# one run: salt, velocity; prints 1 when it perforates by the criterion, else 0
run_at() {
  local salt=$1 v=$2 dir="$out/p$1/v$2" res
  if [ ! -f "$dir/DONE" ]; then
    mkdir -p "$dir"
    (cd "$dir" && $(launch) -in "$here/runway.in" -var decks "$decks" -var mass "$mass" -var v0 "$v" -var hc "$slab" \
        -var salt "$salt" -var packdir "$out/packs" "${extra[@]}" -screen none -log log.lammps > stdout.txt 2>&1 < /dev/null) ||
      { echo "critical.sh: run $dir FAILED (see $dir/log.lammps, $dir/stdout.txt)" >&2; return 1; }
    grep -q '^RESULT runway' "$dir/log.lammps" || { echo "critical.sh: run $dir wrote no RESULT runway line" >&2; return 1; }
    : > "$dir/DONE"
  fi
  res=$(grep '^RESULT runway' "$dir/log.lammps" | tail -n 1)
  awk -v r="$res" -v c="$criterion" -v h="$slab" -v L="$plength" 'BEGIN {
    n = split(r, f, " "); for (i = 1; i <= n; i++) { split(f[i], kv, "="); val[kv[1]] = kv[2] }
    if (!("dop_m" in val) || !("com_depth_m" in val)) exit 1
    d = (c == "com") ? val["com_depth_m"] : (c == "tail") ? val["dop_m"] - L : val["dop_m"]
    print (d >= h) ? 1 : 0 }' || { echo "critical.sh: $dir: its RESULT line has no dop_m / com_depth_m" >&2; return 1; }
}

# one packing's search: bracket, then bisect; writes p<salt>/bracket.txt
search() {
  local salt=$1 lo hi plo phi mid pm runs=0 w
  lo=$(vfmt "$vlo") hi=$(vfmt "$vhi")
  step() { runs=$((runs + 1)); [ $runs -le "$maxruns" ] || { echo "critical.sh: packing $salt: more than $maxruns runs" >&2; return 1; }; }
  step; plo=$(run_at "$salt" "$lo") || return 1
  step; phi=$(run_at "$salt" "$hi") || return 1
  # move the bracket by its width until the lower velocity holds and the upper one perforates
  while [ "$plo" = 1 ] || [ "$phi" = 0 ]; do
    w=$(awk -v a="$lo" -v b="$hi" 'BEGIN { print b - a }')
    if [ "$plo" = 1 ]; then
      awk -v a="$lo" -v w="$w" 'BEGIN { exit !(a - w > 0) }' ||
        { echo "critical.sh: packing $salt: perforates at $lo m/s, and no lower bracket is left above 0" >&2; return 1; }
      hi=$lo phi=1 lo=$(vfmt "$(awk -v a="$lo" -v w="$w" 'BEGIN { print a - w }')")
      step || return 1; plo=$(run_at "$salt" "$lo") || return 1
    else
      lo=$hi plo=0 hi=$(vfmt "$(awk -v b="$hi" -v w="$w" 'BEGIN { print b + w }')")
      step || return 1; phi=$(run_at "$salt" "$hi") || return 1
    fi
  done
  while awk -v a="$lo" -v b="$hi" -v t="$tol" 'BEGIN { exit !(b - a > t + 1e-9) }'; do
    mid=$(vfmt "$(awk -v a="$lo" -v b="$hi" 'BEGIN { print 0.5 * (a + b) }')")
    [ "$mid" != "$lo" ] && [ "$mid" != "$hi" ] || break    # 0.1 m/s: the folders' resolution
    step || return 1; pm=$(run_at "$salt" "$mid") || return 1
    if [ "$pm" = 1 ]; then hi=$mid; else lo=$mid; fi
  done
  echo "$salt $lo $hi $runs" > "$out/p$salt/bracket.txt"
  echo "critical.sh: packing $salt (salt $salt): ($lo, $hi] m/s, $runs runs"
}

echo "critical.sh: $mass kg, slab $slab m, criterion $criterion, bracket $vlo-$vhi m/s to $tol m/s, $npack packing(s), $jobs side by side, $np rank(s) a run"
status=0 running=0
for ((s = 0; s < npack; s++)); do
  rm -f "$out/p$s/bracket.txt"
  search "$s" &
  running=$((running + 1))
  if [ $running -ge "$jobs" ]; then wait -n || status=1; running=$((running - 1)); fi
done
while [ $running -gt 0 ]; do wait -n || status=1; running=$((running - 1)); done

# the brackets, and their range over the packings
{
  echo "mass_kg,slab_thickness_m,criterion,packing,v_low_m_s,v_high_m_s,dem_runs,surrogate_m_s,surrogate_sd_m_s"
  for ((s = 0; s < npack; s++)); do
    [ -f "$out/p$s/bracket.txt" ] && awk -v m="$mass" -v h="$slab" -v c="$criterion" -v sm="${smean:-nan}" -v sd="${ssd:-nan}" \
      '{ printf "%s,%s,%s,%s,%s,%s,%s,%s,%s\n", m, h, c, $1, $2, $3, $4, sm, sd }' "$out/p$s/bracket.txt"
  done
} > "$out/critical.csv.tmp"
mv "$out/critical.csv.tmp" "$out/critical.csv"
ndone=$(($(wc -l < "$out/critical.csv") - 1))
if [ -n "$collect" ]; then
  dirs=()
  for d in "$out"/p*/v*/; do [ -f "$d/DONE" ] && dirs+=("$d"); done
  if [ ${#dirs[@]} -gt 0 ]; then
    "$collect" "${dirs[@]}" -o "$out/runs.csv" --force --quiet || { echo "critical.sh: error: $collect could not write $out/runs.csv" >&2; status=1; }
  fi
fi
[ "$ndone" -eq "$npack" ] || { echo "critical.sh: $((npack - ndone)) of $npack packings not bracketed: run the same command again to resume" >&2; exit 1; }
awk -F, -v m="$mass" -v h="$slab" -v c="$criterion" -v n="$npack" 'NR > 1 { lo = (NR == 2 || $5 < lo) ? $5 : lo; hi = (NR == 2 || $6 > hi) ? $6 : hi; r += $7 }
  END { printf "RESULT critical mass_kg=%s slab_thickness_m=%s criterion=%s v_low_m_s=%s v_high_m_s=%s packings=%d dem_runs=%d\n", m, h, c, lo, hi, n, r }' \
  "$out/critical.csv"
exit $status
