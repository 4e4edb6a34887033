#!/usr/bin/env bash
# The dynamic increase factor (DIF) of the concrete's strength: uniaxial.in
# in compression and in tension at several strain rates with the shot decks'
# rate law, each peak over the quasi-static peak of the same specimen with
# rate-independent bonds, beside the published DIF of a concrete of the same
# fc: CEB-FIP Model Code 1990 in compression (Eqs. 2.1-104/105), Malvar and
# Ross (1998, ACI Materials Journal 95(6), 735-739) in tension.
#
#   bash dif.sh [-d DATA] [-p PARAMS] [-r "1 10 100 300"] [-f FC] [-w WORKDIR] [-- LAMMPS ARGS]
#
# DATA: a specimen of ../prep/pack.in (default: the 7 cm cube, d 6-12 mm, made
# in WORKDIR when absent); PARAMS: concrete_calibrated.params; the rate law
# is the file's c_shot_tau / c_shot_gmax / c_shot_gmaxs (what the shot decks
# apply), and -- LAMMPS ARGS (e.g. -var c_gmaxs 1.5) go to every dynamic run.
# FC: the concrete's strength for the reference curves [Pa] (23e6). Rates in
# 1/s (platen speed / specimen height). Writes WORKDIR/dif.csv (mode, rate,
# peak, DIF, reference DIF, ratio) and prints a RESULT dif line with the
# largest |ratio - 1| of each mode. Resumable: a run whose log holds its
# RESULT is not run again.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd) name=dif.sh
source "$here/driver.sh"
data="" params=$here/concrete_calibrated.params rates="1 10 100 300" fc=23e6 work=dif
while [ $# -gt 0 ]; do
  case $1 in
    -d) data=$2; shift 2 ;;
    -p) params=$2; shift 2 ;;
    -r) rates=$2; shift 2 ;;
    -f) fc=$2; shift 2 ;;
    -w) work=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; break ;;
    *) echo "dif.sh: error: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -f "$params" ] || { echo "dif.sh: error: -p $params: no such parameters file" >&2; exit 2; }
[ -z "$data" ] || [ -f "$data" ] || { echo "dif.sh: error: -d $data: no such specimen" >&2; exit 2; }
awk -v f="$fc" 'BEGIN { exit !(f + 0 > 0) }' || { echo "dif.sh: error: -f $fc: fc must be a positive number [Pa]" >&2; exit 2; }
for r in $rates; do
  [[ $r =~ ^[0-9]+([.][0-9]+)?([eE][-+]?[0-9]+)?$ ]] && awk -v r="$r" 'BEGIN { exit !(r > 0) }' ||
    { echo "dif.sh: error: -r: strain rate '$r' must be a positive number [1/s]" >&2; exit 2; }
done
need_lmp
params=$(cd "$(dirname "$params")" && pwd)/$(basename "$params")
[ -z "$data" ] || data=$(cd "$(dirname "$data")" && pwd)/$(basename "$data")
mkdir -p "$work"
cd "$work"
if [ -z "$data" ]; then
  data=cube7.data
  [ -f "$data" ] || "$lmp" -in "$here/../prep/pack.in" -var decks "$here/.." -var lx 0.07 -var ly 0.07 -var lz 0.07 \
    -var dmin 0.006 -var dmax 0.012 -var out "$data" -screen none -log pack.log
fi
# the specimen's height: the z extent of its box
height=$(awk '/zlo zhi/ { print $2 - $1; exit }' "$data")
# the shot decks' rate law from the parameters file
pvar() { awk -v n="$1" '$1 == "variable" && $2 == n { print $4; exit }' "$params"; }
law=()
tau=$(pvar c_shot_tau) gmax=$(pvar c_shot_gmax) gmaxs=$(pvar c_shot_gmaxs)
[ -n "$tau" ] && law+=(-var c_tau "$tau")
[ -n "$gmax" ] && law+=(-var c_gmax "$gmax")
[ -n "$gmaxs" ] && law+=(-var c_gmaxs "$gmaxs")
peak() {    # peak NAME MODE SPEED ARGS...: the run's largest platen stress
  local name=$1 mode=$2 speed=$3; shift 3
  if ! { [ -f "$name.log" ] && grep -q '^RESULT uniaxial' "$name.log"; }; then
    "$lmp" -in "$here/uniaxial.in" -var decks "$here/.." -var data "$data" -var params "$params" -var mode "$mode" \
      -var rate "$speed" -var image no -var out "$name.csv" "$@" -screen none -log "$name.log" ||
      { echo "dif.sh: error: the run $name failed; see $work/$name.log" >&2; exit 1; }
  fi
  grep '^RESULT uniaxial' "$name.log" | sed 's/.*max_stress_Pa=\([^ ]*\).*/\1/'
}
echo "mode,strain_rate_per_s,peak_Pa,dif,dif_reference,dif_over_reference" > dif.csv.tmp
for mode in compression tension; do
  static=$(peak "static_$mode" "$mode" 0.005 -var c_tau 0)
  echo "dif.sh: $mode: quasi-static peak $static Pa (rate-independent bonds)"
  for r in $rates; do
    speed=$(awk -v r="$r" -v h="$height" 'BEGIN { printf "%.6g", r * h }')
    # the command line's -var first: LAMMPS keeps the first definition of a variable
    p=$(peak "${mode}_$r" "$mode" "$speed" "$@" "${law[@]}")
    # the references: CEB-FIP MC 1990 (compression), Malvar and Ross 1998 (tension), fc0 = 10 MPa
    awk -F, -v m="$mode" -v r="$r" -v p="$p" -v s="$static" -v fc="$fc" 'BEGIN {
      f = fc / 10e6
      if (m == "compression") {
        a = 1 / (5 + 9 * f); g = exp(log(10) * (6.156 * a - 2)); e = r / 30e-6
        ref = (r <= 30) ? exp(1.026 * a * log(e)) : g * exp(log(e) / 3)
      } else {
        d = 1 / (1 + 8 * f); b = exp(log(10) * (6 * d - 2)); e = r / 1e-6
        ref = (r <= 1) ? exp(d * log(e)) : b * exp(log(e) / 3)
      }
      printf "%s,%s,%.6g,%.4f,%.4f,%.4f\n", m, r, p, p / s, ref, p / s / ref }' >> dif.csv.tmp
    echo "dif.sh: $mode at $r /s: $(tail -n 1 dif.csv.tmp | cut -d, -f4-6 | sed 's/,/ (reference /; s/,/, ratio /; s/$/)/')"
  done
done
mv dif.csv.tmp dif.csv
awk -F, 'NR > 1 { e = $6 - 1; if (e < 0) e = -e; if (e > w[$1]) w[$1] = e }
  END { printf "RESULT dif compression_worst=%.4f tension_worst=%.4f file=dif.csv\n", w["compression"], w["tension"] }' dif.csv
