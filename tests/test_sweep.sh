#!/usr/bin/env bash
# decks/runway/sweep.sh on 3 tiny runways: the summary CSV is complete; a
# sweep killed after its first run and started again completes the rest
# without rerunning the first, and one killed in the middle of a checkpointed
# run resumes it from its checkpoint; the LAMMPS-partition path (mpirun -np 2,
# -partition 2x1, uloop) gives the same rows; rows run one after another
# under mpirun all finish; a changed design or a bad row
# is refused.
#   test_sweep.sh <decks-dir> <lmp>
decks=$1 lmp=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
# on exit the background sweep's process group is killed before the scratch folder goes
pid=999999999
scratch_on_exit() { kill -- -$pid 2>/dev/null || true; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# row 3 writes the slab as 0.060: the same slab, so the same packing as 0.06
printf 'run,mass_kg,striking_velocity_m_s,slab_thickness_m\n1,3,100,0.06\n2,3,110,0.06\n3,3,90,0.060\n' > design.csv
tiny=(-- -var width 0.25 -var hs 0.4 -var dmin 0.02 -var dmax 0.03 -var vref tip -var dtfac 0.1 -var image no)
status=0

# 1. start, kill once the first run is done, resume
setsid bash "$decks/runway/sweep.sh" --design design.csv --out s --jobs 1 --lmp "$lmp" "${tiny[@]}" > first.txt 2>&1 &
pid=$!
for _ in $(seq 600); do [ -f s/run_1/DONE ] && break; sleep 0.2; done
[ -f s/run_1/DONE ] || { echo "FAIL: the first run never finished"; cat first.txt; exit 1; }
kill -- -$pid 2>/dev/null || true
wait $pid 2>/dev/null || true
sum1=$(md5sum s/run_1/log.lammps)
[ ! -f s/run_3/DONE ] || { echo "FAIL: the kill came too late (run 3 done)"; status=1; }
bash "$decks/runway/sweep.sh" --design design.csv --out s --jobs 1 --lmp "$lmp" "${tiny[@]}" | tee second.txt
grep -q "3 runs in design.csv, 1 already done, 2 to run" second.txt || { echo "FAIL: the resume did not skip run 1"; status=1; }
grep -q "run 1 done" second.txt && { echo "FAIL: run 1 was rerun"; status=1; }
[ "$(md5sum s/run_1/log.lammps)" = "$sum1" ] || { echo "FAIL: run 1's log changed"; status=1; }
rows=$(tail -n +2 s/summary.csv | wc -l)
[ "$rows" = 3 ] || { echo "FAIL: summary has $rows rows, not 3"; status=1; }
cat s/summary.csv
if tail -n +2 s/summary.csv | awk -F, '{ for (i = 2; i <= 6; i++) if ($i == "" || $i == "nan") bad = 1 } END { exit !bad }'; then
  echo "FAIL: a summary row misses a value"; status=1
fi

npk=$(ls s/packs/*.data | wc -l)
[ "$npk" = 1 ] && echo "ok: 0.06 and 0.060 share one packing" || { echo "FAIL: $npk packings for one slab: $(ls s/packs)"; status=1; }

# 1b. a copy of the decks away from the build (the default --lmp then is
# PATH's lmp): the summary's dem-collect follows --lmp; every run is done,
# so only the summary is rewritten
cp -r "$decks" decks_copy
rm -f s/summary.csv
bash decks_copy/runway/sweep.sh --design design.csv --out s --jobs 1 --lmp "$lmp" "${tiny[@]}" | tee copy.txt
grep -q "3 runs in design.csv, 3 already done, 0 to run" copy.txt && [ "$(tail -n +2 s/summary.csv | wc -l)" = 3 ] &&
  echo "ok: decks copy: the summary rewritten with --lmp's dem-collect" || { echo "FAIL: decks copy: no summary"; status=1; }
# no dem-collect next to --lmp nor on PATH: refused before any run
mkdir -p nocollect && ln -s "$lmp" nocollect/lmp
out=$(PATH=/usr/bin:/bin bash "$decks/runway/sweep.sh" --design design.csv --out nc --lmp "$work/nocollect/lmp" 2>&1) &&
  { echo "FAIL: a sweep without dem-collect accepted"; status=1; }
echo "$out" | grep -qF "dem-collect (it writes the summary) is neither next to $work/nocollect/lmp nor on PATH" && [ ! -d nc/run_1 ] &&
  echo "ok: no dem-collect -> refused" || { echo "FAIL: no dem-collect: $out"; status=1; }

# 1c. checkpoints (--checkpoint 500): a sweep killed in the middle of its run
# resumes that run from its later checkpoint when started again (its first
# log kept as log.part1.lammps) and ends with the DOP of the same row run
# through (s/run_1) within 5e-3 (a resumed run keeps the state, not
# LAMMPS's order of sums: tests/test_checkpoint.sh)
setsid bash "$decks/runway/sweep.sh" --design design.csv --out c --jobs 1 --rows 1 --checkpoint 500 --lmp "$lmp" "${tiny[@]}" > ck1.txt 2>&1 &
pid=$!
for _ in $(seq 1200); do [ -f c/run_1/checkpoint.b.restart ] && break; sleep 0.1; done
kill -- -$pid 2>/dev/null || true
wait $pid 2>/dev/null || true
if [ -f c/run_1/DONE ] || [ ! -f c/run_1/checkpoint.b.restart ]; then
  echo "FAIL: the checkpointed run was not caught between its checkpoints and its end"; cat ck1.txt; status=1
else
  bash "$decks/runway/sweep.sh" --design design.csv --out c --jobs 1 --rows 1 --checkpoint 500 --lmp "$lmp" "${tiny[@]}" | tee ck2.txt
  grep -q "run 1 resumes from its checkpoint .*c/run_1/checkpoint\.[ab]\.restart" ck2.txt || { echo "FAIL: the run did not resume from a checkpoint"; status=1; }
  grep -q "resuming from checkpoint\.[ab]\.restart at step [1-9]" c/run_1/log.lammps || { echo "FAIL: no resuming line in the run's log"; status=1; }
  [ -s c/run_1/log.part1.lammps ] || { echo "FAIL: the first part's log was not kept"; status=1; }
  a=$(grep '^RESULT runway' s/run_1/log.lammps | grep -o 'dop_m=[^ ]*' | cut -d= -f2)
  b=$(grep '^RESULT runway' c/run_1/log.lammps | grep -o 'dop_m=[^ ]*' | cut -d= -f2)
  awk -v a="$a" -v b="$b" 'BEGIN { d = (b - a) / a; d = (d < 0 ? -d : d);
      printf "resumed sweep run: DOP %s against %s run through, rel diff %.3g (limit 5e-3)\n", b, a, d; exit (b == "" || d > 5e-3) }' || status=1
fi
out=$(bash "$decks/runway/sweep.sh" --design design.csv --out c --checkpoint 300 --lmp "$lmp" 2>&1) && { echo "FAIL: --checkpoint 300 accepted"; status=1; }
echo "$out" | grep -q -- "--checkpoint 300 is not a multiple of 500" && echo "ok: --checkpoint 300 -> refused" || { echo "FAIL: --checkpoint 300: $out"; status=1; }

# 2. the partition path gives the same rows
bash "$decks/runway/sweep.sh" --design design.csv --out p --partition --jobs 2 --lmp "$lmp" "${tiny[@]}" | tee part.txt
for r in 1 2 3; do
  a=$(grep "/run_$r," s/summary.csv | cut -d, -f2-) b=$(grep "/run_$r," p/summary.csv | cut -d, -f2-)
  [ -n "$a" ] && [ "$a" = "$b" ] || { echo "FAIL: run $r: serial '$a' vs partition '$b'"; status=1; }
done

# 2b. runs under mpirun (--np 2) one after another: mpirun must not eat the
# rows still to run (it reads stdin); both rows finish
bash "$decks/runway/sweep.sh" --design design.csv --out m --jobs 1 --np 2 --rows 1,2 --lmp "$lmp" "${tiny[@]}" | tee mpi.txt
[ -f m/run_1/DONE ] && [ -f m/run_2/DONE ] || { echo "FAIL: --np 2 did not run both rows"; status=1; }

# --help: the header's usage, no code
help=$(bash "$decks/runway/sweep.sh" --help)
echo "$help" | grep -q -- "--design   CSV with columns" && ! echo "$help" | grep -q "set -euo" &&
  echo "ok: --help" || { echo "FAIL: --help printed: $help"; status=1; }

# 3. refusals
printf 'run,mass_kg,striking_velocity_m_s,slab_thickness_m\n1,3,100,0.08\n' > other.csv
out=$(bash "$decks/runway/sweep.sh" --design other.csv --out s --lmp "$lmp" 2>&1) && { echo "FAIL: another design accepted"; status=1; }
echo "$out" | grep -q "was made from another design" || { echo "FAIL: no message for another design: $out"; status=1; }
printf 'run,mass_kg,striking_velocity_m_s,slab_thickness_m\n1,-3,100,0.08\n' > bad.csv
out=$(bash "$decks/runway/sweep.sh" --design bad.csv --out b --lmp "$lmp" 2>&1) && { echo "FAIL: a bad row accepted"; status=1; }
echo "$out" | grep -q "bad.csv:2: bad row (run 1, mass -3" || { echo "FAIL: no message for the bad row: $out"; status=1; }
out=$(bash "$decks/runway/sweep.sh" --design design.csv --out s --np x 2>&1) && { echo "FAIL: --np x accepted"; status=1; }
echo "$out" | grep -q -- "--np x is not a positive integer" || { echo "FAIL: no message for --np x"; status=1; }
for c in "--bogus|unknown option '--bogus'" "--design /nonexistent.csv|--design /nonexistent.csv: no such file" \
         "--lmp /nonexistent/lmp|--lmp /nonexistent/lmp: not found" "--rows 7,8|--rows 7,8: none of them is in design.csv"; do
  opt=${c%%|*} msg=${c#*|}
  # shellcheck disable=SC2086
  out=$(bash "$decks/runway/sweep.sh" --design design.csv --out r $opt 2>&1) && { echo "FAIL: $opt accepted"; status=1; }
  echo "$out" | grep -qF -- "$msg" && echo "ok: $opt -> $msg" || { echo "FAIL: $opt: no '$msg' in: $out"; status=1; }
done
exit $status
