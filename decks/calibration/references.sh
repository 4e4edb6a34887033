#!/usr/bin/env bash
# The quasi-static references of a concrete parameters file, without the
# shots (decks/calibration/README.md): the isotropic compaction
# (compaction.in on a 10 cm flat cube, d 6-12 mm) against the HJC equation
# of state scaled to fc 23 MPa (../data/compaction_reference_hjc.csv), and
# the triaxial envelope at 0 (uniaxial.in), 10, 50, 100 and 200 MPa
# (triaxial.in on the 7 cm flat cube) against sigma_1 = fc + 4.1 sigma_3
# (Richart, Brandtzaeg and Brown 1928). Writes, in the work folder, the
# packings, each run's log and curve, and the tables
# calibration_compaction.csv and calibration_triaxial_envelope.csv (the
# measured copies are in doc/results/). A run whose log holds its RESULT
# line is not run again (resumable: rerun the same command after a stop).
#
#   bash references.sh [-w WORKDIR] [-p PARAMS] [-s] [-- LAMMPS ARGS]
#
# -s (screen): only the compaction and the 50 MPa triaxial test, both on
# the 7 cm flat cube, the triaxial test loaded as the envelope's (about 6
# minutes on one core): screen.csv with the triaxial peak against Richart's, the pressure
# at 1% and 5% volumetric strain and the strain at 0.8 GPa against HJC,
# the measures a candidate contact law is screened by (doc/results/
# gather_crush_references.py gathers several folders into one table).
#
# Defaults: the work folder references/ in the current folder, this
# folder's concrete_calibrated.params; 1 rank, one run at a time; lmp from
# the PATH, else the build tree. About 15 minutes on one core of a 2-core
# machine (the compaction 5, the four triaxial tests 2 each).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd) name=references.sh
source "$here/driver.sh"
work=references params=$here/concrete_calibrated.params screen=no
while [ $# -gt 0 ]; do
  case $1 in
    -w) work=$2; shift 2 ;;
    -p) params=$2; shift 2 ;;
    -s) screen=yes; shift ;;
    -h|--help) usage; exit 0 ;;
    --) shift; break ;;
    *) echo "references.sh: error: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -f "$params" ] || { echo "references.sh: error: -p $params: no such file" >&2; exit 2; }
params=$(cd "$(dirname "$params")" && pwd)/$(basename "$params")
need_lmp
ref=$here/../data/compaction_reference_hjc.csv
[ -f "$ref" ] || { echo "references.sh: error: $ref: no such file" >&2; exit 2; }
mkdir -p "$work" && cd "$work"
decks=$here/..
common=(-var decks "$decks" -var params "$params" "$@")
# run <log> <deck> <args...>: once, unless its log already has a RESULT line
run() {
  local log=$1 deck=$2; shift 2
  if [ -f "$log" ] && grep -q '^RESULT' "$log"; then echo "references.sh: $log done"; return; fi
  echo "references.sh: $deck $*"
  "$lmp" -in "$here/$deck" "${common[@]}" "$@" -screen none -log "$log" ||
    { echo "references.sh: error: $deck failed, see $work/$log" >&2; tail -n 3 "$log" >&2; exit 1; }
}
pack() {    # pack <data> <size>
  [ -f "$1" ] && return
  echo "references.sh: pack.in $2 m flat cube -> $1"
  "$lmp" -in "$decks/prep/pack.in" -var lx "$2" -var ly "$2" -var lz "$2" -var faces flat -var out "$1" \
    -screen none -log "log_pack_$1" || { echo "references.sh: error: pack.in failed (log_pack_$1)" >&2; exit 1; }
}
pack cubef.data 0.07
tri=(-var data cubef.data -var rate 0.05)    # the triaxial tests' loading (the envelope's below)
# ---- the screen: compaction and the 50 MPa triaxial test on the 7 cm cube
val() { grep '^RESULT' "$1" | tail -n 1 | tr ' ' '\n' | sed -n "s/^$2=//p"; }
if [ $screen = yes ]; then
  run log_screen_compaction compaction.in -var data cubef.data -var out screen_compaction.csv
  run log_screen_50MPa triaxial.in "${tri[@]}" -var pconf 50e6 -var strain_max 0.05 -var drop 0 -var out screen_triaxial_50MPa.csv
  richart=$(awk 'BEGIN { printf "%.6g", 23e6 + (4.1 - 1) * 50e6 }')    # q = sigma_1 - sigma_3 of Richart's sigma_1
  {
    echo "q_peak_50MPa,q_over_richart,p_at_1pct_MPa,p_at_5pct_MPa,strain_at_plock,args"
    awk -v q="$(val log_screen_50MPa q_peak_Pa)" -v r="$richart" -v p1="$(val log_screen_compaction p_at_1pct_Pa)" \
        -v p5="$(val log_screen_compaction p_at_5pct_Pa)" -v e="$(val log_screen_compaction strain_at_plock)" -v a="$*" \
        'BEGIN { printf "%.1f,%.2f,%.0f,%.0f,%.3f,%s\n", q / 1e6, q / r, p1 / 1e6, p5 / 1e6, e, a }'
  } > screen.csv
  echo "references.sh: $work/screen.csv"
  cat screen.csv
  exit 0
fi
pack cube10f.data 0.1
run log_compaction compaction.in -var data cube10f.data -var out compaction.csv
run log_0MPa uniaxial.in "${tri[@]}" -var image no -var out uniaxial_0MPa.csv
for p in 10 50 100 200; do
  run log_${p}MPa triaxial.in "${tri[@]}" -var pconf ${p}e6 -var strain_max 0.05 -var drop 0 -var out triaxial_${p}MPa.csv
done

# ---- the tables: the measured numbers beside the references
# HJC (scaled) at a volumetric strain, and the strain at a pressure, by
# linear interpolation in the reference table
hjc_p() { awk -F, -v e="$1" '!/^#/ && $1 != "mu" { if ($2 >= e && n) { printf "%.6g", p0 + ($3 - p0) * (e - e0) / ($2 - e0); exit } e0 = $2; p0 = $3; n = 1 }' "$ref"; }
hjc_e() { awk -F, -v p="$1" '!/^#/ && $1 != "mu" { if ($3 >= p && n) { printf "%.6g", e0 + ($2 - e0) * (p - p0) / ($3 - p0); exit } e0 = $2; p0 = $3; n = 1 }' "$ref"; }
# the commands in the tables: the parameters file and the LAMMPS arguments this call was given
pargs="-var params $(basename "$params")${*:+ $*}"
c="lmp -in compaction.in -var data cube10f.data $pargs"
l=log_compaction
{
  echo "quantity,unit,hjc_reference,simulated,simulated_over_reference,command"
  row() { awk -v q="$1" -v u="$2" -v r="$3" -v s="$4" -v sc="$5" -v c="$c" 'BEGIN {
      if (s == "none" || s == "") { printf "%s,%s,%.4g,none,,%s\n", q, u, r * sc, c; exit }
      printf "%s,%s,%.4g,%.4g,%.2f,%s\n", q, u, r * sc, s * sc, s / r, c }'; }
  row "elastic bulk modulus" GPa 16.667e9 "$(val $l bulk_modulus_Pa)" 1e-9
  row "crush pressure (leaves the elastic line by 5%)" MPa 7.667e6 "$(val $l crush_pressure_Pa)" 1e-6
  row "pressure at 1% of the bonds broken" MPa 7.667e6 "$(val $l p_at_1pct_broken_Pa)" 1e-6
  row "pressure at 1% volumetric strain" MPa "$(hjc_p 0.01)" "$(val $l p_at_1pct_Pa)" 1e-6
  row "pressure at 5% volumetric strain" MPa "$(hjc_p 0.05)" "$(val $l p_at_5pct_Pa)" 1e-6
  row "pressure at 10% volumetric strain" MPa "$(hjc_p 0.10)" "$(val $l p_at_10pct_Pa)" 1e-6
  row "volumetric strain at 0.8 GPa (HJC's lock)" - "$(hjc_e 0.8e9)" "$(val $l strain_at_plock)" 1
  pe=$(val $l end_pressure_Pa)
  row "volumetric strain at the ramp's end ($(awk -v p="$pe" 'BEGIN { printf "%.2g", p / 1e9 }') GPa)" - "$(hjc_e "$pe")" "$(val $l end_strain)" 1
} > calibration_compaction.csv
fc=23e6 k=4.1
{
  echo "confinement_MPa,q_peak_MPa,strain_at_peak,k,q_richart_MPa,q_over_richart,command"
  for p in 0 10 50 100 200; do
    if [ $p = 0 ]; then
      q=$(val log_0MPa max_stress_Pa) e=$(val log_0MPa strain_at_max)
      cmd="lmp -in uniaxial.in -var data cubef.data $pargs -var rate 0.05 -var image no"
    else
      q=$(val log_${p}MPa q_peak_Pa) e=$(val log_${p}MPa strain_at_peak)
      cmd="lmp -in triaxial.in -var data cubef.data $pargs -var pconf ${p}e6 -var rate 0.05 -var strain_max 0.05 -var drop 0"
    fi
    awk -v p="$p" -v q="$q" -v e="$e" -v fc="$fc" -v k="$k" -v c="$cmd" 'BEGIN {
      s3 = p * 1e6; r = fc + (k - 1) * s3
      kk = (s3 > 0) ? sprintf("%.2f", (q + s3 - fc) / s3) : ""
      printf "%d,%.1f,%.2f%%,%s,%.1f,%.2f,%s\n", p, q / 1e6, 100 * e, kk, r / 1e6, q / r, c }'
  done
} > calibration_triaxial_envelope.csv
echo "references.sh: $work/calibration_compaction.csv, $work/calibration_triaxial_envelope.csv"
cat calibration_compaction.csv calibration_triaxial_envelope.csv
