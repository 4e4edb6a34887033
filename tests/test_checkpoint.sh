#!/usr/bin/env bash
# Checkpoints of the shot decks (decks/common/checkpoint.in, resume.in) on the
# tiny concrete target of test_validation.sh, settled under gravity first:
#  1. a shot writing a checkpoint every 1,000 steps is the shot without (the
#     same RESULT line and deceleration history: restart files written
#     during a run changed it before bond_style bpm/mohr's fix);
#  2. the shot resumed from its later checkpoint (`-var resume`), on 1 and
#     on 2 ranks, and the elastic rim and the symmetry quarter resumed on 1
#     rank: the history's first 5 lines (50 steps) from the checkpoint's
#     step equal the uninterrupted run's to the printed digit (the state
#     came back: the body, its force, the clock, the bonds' and contacts'
#     histories), each step once in the same files, and the RESULT's DOP and
#     time within 5e-3, its broken-bond counts within 2% (LAMMPS's restarts
#     keep the state, not the order of its sums: where the atoms' order
#     differs a resumed run parts from the uninterrupted one at round-off,
#     which a breaking target amplifies: the elastic rim's forces differ by
#     1e-16 after 10 steps, 1e-9 after 100; measured, doc/decks.md); the
#     target is not settled again;
#  3. a bad checkpoint interval, a missing restart file or checkpoint
#     variables, and a resumed command that differs from the checkpoint
#     stop with a message naming the value.
#   test_checkpoint.sh <lmp> <decks-dir>
lmp=$1 decks=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
status=0
# (a -var given twice keeps its first value: the refusals below build their own lists)
common=(-var decks "$decks" -var radius 0.16 -var depth 0.8 -var dmin 0.02 -var dmax 0.03
        -var packdir "$work/packs" -var ncompact 4000 -var nrelax 1000 -var image no)
base=("${common[@]}" -var v0 150)
args=("${base[@]}" -var gravity 9.80665)
shot() {  # shot <np> <log> [vars...]
  local np=$1 log=$2
  shift 2
  mpirun -np "$np" "$lmp" -in "$decks/validation/concrete.in" "$@" -screen none -log "$log" ||
    { echo "FAIL: concrete.in $* failed"; tail -n 5 "$log"; exit 1; }
}
result() { grep '^RESULT validation' "$1" | tail -n 1; }
field() { echo "$1" | tr ' ' '\n' | awk -F= -v k="$2" '$1 == k {print $2}'; }
data() { grep -v '^#' "$1"; }
records() {  # 'step record...' of a broken_bonds.dump, in file order
  awk '/^ITEM: TIMESTEP/ { getline; step = $1; rec = 0; next }
       /^ITEM: ENTRIES/ { rec = 1; next } /^ITEM:/ { rec = 0; next }
       rec { print step, $0 }' "$1"
}

# 1. with and without checkpoints
shot 1 log_ck "${args[@]}" -var checkpoint 1000 -var outdir ck
shot 1 log_plain "${args[@]}" -var outdir plain
ck=$(result log_ck) plain=$(result log_plain)
echo "checkpoints every 1000 steps: $ck"
echo "no checkpoints:               $plain"
for f in checkpoint.a.restart checkpoint.b.restart checkpoint.vars; do
  [ -s "ck/$f" ] || { echo "FAIL: ck/$f missing or empty"; status=1; }
done
grep -q "settled in" log_ck || { echo "FAIL: the target was not settled under gravity"; status=1; }
[ -n "$ck" ] && [ "$ck" = "$plain" ] || { echo "FAIL: writing checkpoints changed the RESULT"; status=1; }
cmp -s <(data ck/deceleration.txt) <(data plain/deceleration.txt) || { echo "FAIL: writing checkpoints changed the deceleration history"; status=1; }

# 2. resumed from the later checkpoint (restart files a and b alternate)
latest() {  # the restart file of the later step
  for f in "$1"/checkpoint.a.restart "$1"/checkpoint.b.restart; do
    printf 'read_restart %s\nprint "STEP $(step)"\n' "$f" > probe.in
    "$lmp" -in probe.in -screen none -log probe.log >/dev/null 2>&1 || true
    echo "$(grep '^STEP' probe.log | awk '{print $2}') $f"
  done | sort -n | tail -n 1 | awk '{print $2}'
}
# the history after the resume step and the RESULT against the uninterrupted run's
compare() {  # compare <name> <log> <outdir> <reference log> <reference outdir>
  local name=$1 log=$2 out=$3 rlog=$4 rout=$5 rs a b
  rs=$(grep '^concrete.in: resuming from' "$log" | awk '{for (i = 1; i <= NF; i++) if ($i == "step") print $(i + 1)}')
  [ -n "$rs" ] && [ "$rs" -gt 0 ] || { echo "FAIL: $name: no resuming line"; status=1; return; }
  ! grep -q "settled in" "$log" || { echo "FAIL: $name: the resumed run settled the target again"; status=1; }
  cmp -s <(data "$out/deceleration.txt" | awk -v s="$rs" '$1 >= s' | head -n 5) \
         <(data "$rout/deceleration.txt" | awk -v s="$rs" '$1 >= s' | head -n 5) ||
    { echo "FAIL: $name: the history differs from step $rs on:"; diff <(data "$out/deceleration.txt" | awk -v s="$rs" '$1 >= s' | head -n 5) \
        <(data "$rout/deceleration.txt" | awk -v s="$rs" '$1 >= s' | head -n 5) | head -n 4; status=1; }
  data "$out/deceleration.txt" | awk -v n="$name" 'NR > 1 && $1 <= last { print "FAIL: " n ": deceleration.txt: step " $1 " after " last; bad = 1 } { last = $1 } END { exit bad }' || status=1
  records "$out/broken_bonds.dump" | awk -v n="$name" '$1 < last { print "FAIL: " n ": broken_bonds.dump: step " $1 " after " last; bad = 1; exit } { last = $1 } END { exit bad }' || status=1
  a=$(result "$rlog") b=$(result "$log")
  [ -n "$b" ] || { echo "FAIL: $name: no RESULT"; status=1; return; }
  if [ "$a" = "$b" ]; then echo "$name (from step $rs): the same RESULT line"; return; fi
  for kt in dop_m:5e-3 time_s:5e-3 broken_tension:0.02 broken_shear:0.02; do
    awk -v k="${kt%%:*}" -v t="${kt#*:}" -v n="$name" -v x="$(field "$a" "${kt%%:*}")" -v y="$(field "$b" "${kt%%:*}")" 'BEGIN {
        d = (y - x) / x; d = (d < 0 ? -d : d);
        printf "%s: %s %s against %s, rel diff %.3g (limit %s)\n", n, k, y, x, d, t; exit (d > t + 0 || y == "") }' || status=1
  done
}
cp -r ck res1
rfile=$(latest res1)
shot 1 log_res1 "${args[@]}" -var checkpoint 1000 -var outdir res1 -var resume "$rfile"
compare "resumed on 1 rank" log_res1 res1 log_ck ck
echo "  $(data res1/deceleration.txt | wc -l) history lines and $(records res1/broken_bonds.dump | wc -l) broken-bond records (uninterrupted: $(data ck/deceleration.txt | wc -l), $(records ck/broken_bonds.dump | wc -l))"
cp -r ck res2
shot 2 log_res2 "${args[@]}" -var outdir res2 -var resume "res2/${rfile#res1/}"
compare "resumed on 2 ranks" log_res2 res2 log_ck ck

# the elastic rim (its spring and dashpot from the checkpoint) and the symmetry quarter
for case in "elastic -var rim elastic" "quarter -var symmetry quarter"; do
  set -- $case
  name=$1
  shift
  shot 1 "log_${name}" "${base[@]}" "$@" -var checkpoint 1000 -var outdir "$name"
  cp -r "$name" "${name}_res"
  shot 1 "log_${name}_res" "${base[@]}" "$@" -var outdir "${name}_res" -var resume "$(latest "${name}_res")"
  compare "$name resumed" "log_${name}_res" "${name}_res" "log_${name}" "$name"
done

# 3. refusals
refuse() {  # refuse <expected message> <vars...> (all of them)
  local want=$1
  shift
  if "$lmp" -in "$decks/validation/concrete.in" "$@" -screen none -log log_bad >/dev/null 2>&1 &&
     ! grep -q '^ERROR' log_bad; then
    echo "FAIL: accepted $*"; status=1; return
  fi
  if grep -q "^ERROR: .*$want" log_bad; then echo "refused: $(grep -m1 '^ERROR' log_bad)"
  else echo "FAIL: $* : expected '$want', got: $(grep -m1 'ERROR' log_bad)"; status=1; fi
}
refuse "checkpoint = 700 must be a multiple of the broken-bond output interval 500" "${args[@]}" -var checkpoint 700 -var outdir bad1
refuse "checkpoint = 2.5: use a whole number" "${args[@]}" -var checkpoint 2.5
refuse "checkpoint = -500: use a whole number" "${args[@]}" -var checkpoint -500
refuse "resume = nowhere.restart: no such restart file" "${args[@]}" -var resume nowhere.restart
refuse "no checkpoint variables nowhere.vars" "${args[@]}" -var outdir res1 -var resume "$rfile" -var resumevars nowhere.vars
refuse "differs from the checkpoint .* v0 = 200 (checkpoint 150)" "${common[@]}" -var gravity 9.80665 -var v0 200 -var outdir res1 -var resume "$rfile"
refuse "differs from the checkpoint .* gravity = 0 (checkpoint 9.80665)" "${base[@]}" -var gravity 0 -var outdir res1 -var resume "$rfile"
exit $status
