#!/usr/bin/env bash
# The penetration-resistance test at several velocities, then the fit:
# decks/calibration/resistance.in once a velocity, each run in its own
# folder v<V>/ of the work folder (they share one packing, made by the
# first), then dem-resistance over the folders: RESULT resistance R_MPa N
# rms_MPa (doc/dem_resistance.md), resistance.csv and resistance.png.
# A velocity whose folder already holds a finished run is not run again
# (resumable: rerun the same command after a stop).
#
#   bash resistance.sh [-t concrete|sand] [-v "50 150 250 400"] [-n RANKS] [-w WORKDIR] [-- LAMMPS ARGS]
#
# Defaults: concrete at 50 150 250 400 m/s (density 2380 kg/m^3 for the fit:
# concrete_calibrated.params' c_rho), sand at 100 300 500 700 m/s
# (density 1480); 2 ranks; the work folder resistance_<target> in the
# current folder; the fit from two calibres to two thirds of the target's
# depth. lmp and dem-resistance: from the PATH, else the build tree.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd) name=resistance.sh
source "$here/driver.sh"
target=concrete velocities="" np=2 work=""
while [ $# -gt 0 ]; do
  case $1 in
    -t) target=$2; shift 2 ;;
    -v) velocities=$2; shift 2 ;;
    -n) np=$2; shift 2 ;;
    -w) work=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; break ;;
    *) echo "resistance.sh: error: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case $target in
  concrete) : "${velocities:=50 150 250 400}"; density=2380; depth=0.90 ;;
  sand) : "${velocities:=100 300 500 700}"; density=1480; depth=0.6 ;;
  *) echo "resistance.sh: error: -t $target: use concrete or sand" >&2; exit 2 ;;
esac
# the fitted stretch ends at two thirds of the target's depth (-var depth
# among the LAMMPS arguments, else the deck's default): deeper, the rubble
# pushed against the held bottom is felt (doc/dem_resistance.md)
args=("$@")
for ((i = 0; i + 2 < ${#args[@]}; i++)); do
  [ "${args[i]}" = -var ] && [ "${args[i+1]}" = depth ] && depth=${args[i+2]}
done
to=$(awk -v d="$depth" 'BEGIN { printf "%.6g", 2 * d / 3 }')
[[ $np =~ ^[1-9][0-9]*$ ]] || { echo "resistance.sh: error: -n $np: ranks must be a positive integer" >&2; exit 2; }
for v in $velocities; do
  [[ $v =~ ^[0-9]+([.][0-9]+)?$ ]] && awk -v v="$v" 'BEGIN { exit !(v > 0) }' ||
    { echo "resistance.sh: error: -v: velocity '$v' must be a positive number" >&2; exit 2; }
done
need_lmp
fit=$(tool dem-resistance)
work=${work:-resistance_$target}
mkdir -p "$work/packs"
run=("$lmp"); [ "$np" -gt 1 ] && run=(mpirun -np "$np" "$lmp")
dirs=()
for v in $velocities; do
  d=$work/v$v
  dirs+=("$d")
  if [ -f "$d/log.lammps" ] && grep -q '^RESULT resistance_run' "$d/log.lammps"; then
    echo "resistance.sh: v $v m/s: done ($d)"; continue
  fi
  mkdir -p "$d"
  echo "resistance.sh: v $v m/s: running in $d"
  start=$(date +%s)
  (cd "$d" && "${run[@]}" -in "$here/resistance.in" -var target "$target" -var v0 "$v" -var decks "$here/.." \
     -var packdir ../packs "$@" -screen none -log log.lammps) ||
    { echo "resistance.sh: error: the run at $v m/s failed; see $d/log.lammps" >&2; tail -n 3 "$d/log.lammps" >&2; exit 1; }
  echo "resistance.sh: v $v m/s: $(( $(date +%s) - start )) s, $(grep '^RESULT resistance_run' "$d/log.lammps" | cut -d' ' -f3-)"
done
"$fit" "${dirs[@]}" --density "$density" --to "$to" -o "$work/resistance.csv" --png "$work/resistance.png" --force
