#!/usr/bin/env bash
# The styles as a LAMMPS package (cmake/lammps-package.sh): assembled flat in
# a temporary folder, every source compiles there with only that folder and
# the stock LAMMPS headers on the include path (as in a LAMMPS src/RUNWAYDEM);
# the core (src/) includes nothing but itself and the standard library; the
# /omp variants come in OPENMP/ and compile there too; the assembly refuses
# a non-empty destination.
#   test_package.sh CXX [-I... -D...]
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cxx=$1; shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
fail() { echo "FAIL: $*"; status=1; }
bash "$top/cmake/lammps-package.sh" "$work/RUNWAYDEM" || fail "lammps-package.sh"
[ -e "$work/RUNWAYDEM/runwaydem_plugin.cpp" ] && fail "the plugin entry is in the package"
for s in BondStyle PairStyle FixStyle ComputeStyle CommandStyle; do
  grep -q "^$s(" "$work"/RUNWAYDEM/*.h || fail "no $s in the package"
done
n=$(grep -l '^\(Bond\|Pair\|Fix\|Compute\|Command\)Style(' "$work"/RUNWAYDEM/*.h | wc -l)
[ "$n" = 7 ] || fail "$n style headers, expected 7"
# the /omp variants in OPENMP/ (for LAMMPS's src/OPENMP), none in the package itself
n_omp=$(grep -l '^\(Bond\|Pair\)Style(.*/omp,' "$work"/RUNWAYDEM/OPENMP/*.h 2> /dev/null | wc -l)
[ "$n_omp" = 2 ] || fail "$n_omp /omp style headers in OPENMP/, expected 2"
grep -l '^\(Bond\|Pair\)Style(.*/omp,' "$work"/RUNWAYDEM/*.h > /dev/null 2>&1 && fail "an /omp style outside OPENMP/"
for f in "$work"/RUNWAYDEM/*.cpp "$work"/RUNWAYDEM/OPENMP/*.cpp; do
  "$cxx" -std=c++17 -fsyntax-only -fopenmp -I"$work/RUNWAYDEM" "$@" "$f" 2> "$work/err.txt" ||
    { fail "$(basename "$f") does not compile in the flat package"; head -n 5 "$work/err.txt"; }
done
# the core: quoted includes only of its own files
for f in "$top"/src/*.h "$top"/src/*.cpp; do
  for h in $(grep -o '#include "[^"]*"' "$f" | sed 's/#include "\(.*\)"/\1/'); do
    [ -e "$top/src/$h" ] || fail "$(basename "$f") includes $h, which is not in src/ (the core includes no style or LAMMPS header)"
  done
done
mkdir -p "$work/full" && touch "$work/full/x"
out=$(bash "$top/cmake/lammps-package.sh" "$work/full" 2>&1) && fail "a non-empty destination was not refused"
echo "$out" | grep -q "exists and is not empty" || fail "refusal message: $out"
[ "$status" = 0 ] && echo "PASS: $n styles and $n_omp /omp variants, $(ls "$work"/RUNWAYDEM/*.cpp "$work"/RUNWAYDEM/OPENMP/*.cpp | wc -l) sources compile flat"
exit "$status"
