#!/usr/bin/env bash
# doc/results' gather scripts on hand-made run folders: the rows they write
# from a resistance.csv (dem-resistance), a screen.csv (references.sh -s) and
# oedometer.in and triaxial_periodic.in logs,
# and their refusals (a missing folder, a malformed spec, a bad file).
#   test_gather.sh <source-dir>
src=$1
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
status=0
fail() { echo "FAIL: $*"; status=1; }
mkdir -p res scr bad
cat > res/resistance.csv <<'CSV'
from_m,to_m,run,velocity_m_s,rho_v2_MPa,sigma_MPa,fit_R_MPa,fit_N,fit_rms_MPa
0.15,0.23,res/v150,150,53.55,183.3,100.0,1.5,10.0
0.23,0.30,res/v150,150,53.55,200.0,120.0,1.7,12.0
all,all,res/v150,150,53.55,190.0,110.04,1.604,11.26
all,all,res/v400,400,380.8,700.0,110.04,1.604,11.26
CSV
printf 'q_peak_50MPa,q_over_richart,p_at_1pct_MPa,p_at_5pct_MPa,strain_at_plock,args\n136.2,0.77,103,182,0.110,-var c_crush 23e6 -var c_lock 0.05\n' > scr/screen.csv
printf 'q_peak_50MPa,args\n1,x\n' > bad/screen.csv
python3 "$src/doc/results/gather_resistance.py" r.csv 'the law|res|-var c_crush 23e6' || fail "gather_resistance"
grep -qx 'the law,-var c_crush 23e6,150 400,110.0,1.60,11.3,100-120,1.50-1.70,190.0 / 700.0,3.55 / 1.84' r.csv ||
  { fail "gather_resistance row"; cat r.csv; }
# the same row from a specs file (@FILE: one spec a line, # comments skipped)
printf '# the rows\n\nthe law|res|-var c_crush 23e6\n' > specs.txt
python3 "$src/doc/results/gather_resistance.py" r2.csv @specs.txt || fail "gather_resistance @specs.txt"
cmp -s r.csv r2.csv || { fail "gather_resistance @specs.txt row"; cat r2.csv; }
python3 "$src/doc/results/gather_crush_references.py" c.csv 'lock 0.05|scr' || fail "gather_crush_references"
grep -qx 'lock 0.05,136.2,0.77,103,182,0.110,-var c_crush 23e6 -var c_lock 0.05' c.csv ||
  { fail "gather_crush_references row"; cat c.csv; }
printf 'RESULT oedometer e_p0=0.8181294 e_100kPa=0.8179 e_1MPa=0.8153751 e_10MPa=0.4911702 compression_index=0.5133828 yield_stress_Pa=2318695.46 K0_1MPa=0.6777278 p0_Pa=20e3\n' > oedo.log
printf 'RESULT oedometer e_p0=0.8 e_1MPa=none\n' > oedo_bad.log
python3 "$src/doc/results/gather_logs.py" o.csv 's_crush 5 MPa|oedo.log|-var s_crush 5e6' || fail "gather_logs"
grep -qx 's_crush 5 MPa,-var s_crush 5e6,0.8181,0.8154,0.4912,0.513,2.32,0.678' o.csv ||
  { fail "gather_logs row"; cat o.csv; }
refused() {  # refused <pattern> <command...>: non-zero exit and the message
  local pat=$1; shift
  out=$("$@" 2>&1) && { fail "accepted: $*"; return; }
  echo "$out" | grep -q -- "$pat" || fail "message of '$*' lacks '$pat': $out"
}
refused "nothere/screen.csv: no such file" python3 "$src/doc/results/gather_crush_references.py" x.csv 'n|nothere'
refused "expected NAME|WORKDIR" python3 "$src/doc/results/gather_crush_references.py" x.csv 'noname'
refused "expected one row with columns" python3 "$src/doc/results/gather_crush_references.py" x.csv 'b|bad'
refused "nothere/resistance.csv: no such file" python3 "$src/doc/results/gather_resistance.py" x.csv 'n|nothere|'
refused "expected NAME|WORKDIR|ARGS" python3 "$src/doc/results/gather_resistance.py" x.csv 'n|res'
refused "nospecs.txt: cannot read the specs file" python3 "$src/doc/results/gather_resistance.py" x.csv @nospecs.txt
: > empty.txt
refused "no specs (an empty specs file?)" python3 "$src/doc/results/gather_resistance.py" x.csv @empty.txt
printf 'RESULT triaxial_periodic pconf_Pa=200e3 phi_peak_deg=36.51 strain_at_peak=0.1734 phi_end_deg=35.2 ev_end=0.0412 ev_max=0.0433 e_end=0.7435\n' > tx.log
python3 "$src/doc/results/gather_logs.py" t.csv '200 kPa|tx.log|-var pconf 200e3' || fail "gather_logs triaxial"
grep -qx '200 kPa,-var pconf 200e3,200,36.5,0.173,35.2,0.0412,0.0433,0.7435' t.csv || { fail "gather_logs triaxial row"; cat t.csv; }
refused "tx.log: a triaxial_periodic run among oedometer runs (one table a deck)" python3 "$src/doc/results/gather_logs.py" x.csv 'o|oedo.log|' 't|tx.log|'
refused "nothere.log: no such file" python3 "$src/doc/results/gather_logs.py" x.csv 'n|nothere.log|'
refused "expected NAME|LOG|ARGS" python3 "$src/doc/results/gather_logs.py" x.csv 'n|oedo.log'
refused "the RESULT line lacks e_10MPa,compression_index" python3 "$src/doc/results/gather_logs.py" x.csv 'n|oedo_bad.log|'
refused "unknown option '-x'" bash "$src/decks/calibration/references.sh" -x
[ $status = 0 ] && echo "PASS: gather scripts"
exit $status
