#!/usr/bin/env bash
# README command 1: install, build, and run the main job end to end: the quick
# runway example (decks/runway/runway.in at its default quick resolution:
# 13 kg BETAR-like ogive at 200 m/s on a 30 cm slab over 60 cm of sand,
# ~32,000 spheres, settled under gravity, about 5 minutes on 2 cores with
# its packing, 3.5 without: README), then
# the collector (data set row + deceleration plot).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
bash scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
out="${RUNWAYDEM_OUT:-runs/main}"
mkdir -p "$out"
cd "$out"
# the cores (nproc alone would return OMP_NUM_THREADS, exported above)
np=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc 2>/dev/null || echo 2); [ "$np" -gt 2 ] && np=2
mpirun -np "$np" "$root/build/lmp" -in "$root/decks/runway/runway.in" -var decks "$root/decks" "$@" -log log.lammps
"$root/build/dem-collect" . -o dataset.csv --force --quiet --decel-png deceleration.png
echo "main: outputs in $out (log.lammps, deceleration.txt/.png, broken_bonds.dump, section.png, final.dump, dataset.csv)"
grep -E "^RESULT runway" log.lammps
