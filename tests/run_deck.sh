#!/usr/bin/env bash
# Run a deck in a fresh temporary directory and check its RESULT line.
#   run_deck.sh <np> <lmp> <deck> <reference-file> <tolerance> [extra lmp args...]
# The reference file holds "key value" lines; each key's value in the RESULT
# line must lie within the relative tolerance.  Every file listed after
# "files:" in the reference must exist and be non-empty.
set -euo pipefail
np=$1 lmp=$2 deck=$3 ref=$4 tol=$5
shift 5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
if [ "$np" -gt 1 ]; then
  mpirun -np "$np" "$lmp" -in "$deck" -log log.lammps "$@" > stdout.txt 2>&1 || { cat stdout.txt; exit 1; }
else
  "$lmp" -in "$deck" -log log.lammps "$@" > stdout.txt 2>&1 || { cat stdout.txt; exit 1; }
fi
result=$(grep -E "^RESULT" log.lammps | tail -n 1) || { echo "no RESULT line"; tail -20 stdout.txt; exit 1; }
echo "$result"
status=0
while read -r key val; do
  [ -z "$key" ] && continue
  if [ "$key" = "files:" ]; then
    for f in $val; do
      [ -s "$f" ] || { echo "FAIL: output file $f missing or empty"; status=1; }
    done
    continue
  fi
  got=$(echo "$result" | tr ' ' '\n' | awk -F= -v k="$key" '$1==k {print $2}')
  [ -n "$got" ] || { echo "FAIL: $key not in RESULT"; status=1; continue; }
  awk -v g="$got" -v r="$val" -v t="$tol" -v k="$key" 'BEGIN {
      d = (g - r) / (r == 0 ? 1 : r); if (d < 0) d = -d;
      if (d > t) { printf "FAIL: %s = %s, reference %s (rel. diff %.4f > %s)\n", k, g, r, d, t; exit 1 }
      printf "ok: %s = %s, reference %s (rel. diff %.4f)\n", k, g, r, d }' || status=1
done < "$ref"
exit $status
