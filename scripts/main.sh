#!/usr/bin/env bash
# README command 1: install, build, and run the main job end to end.
# (Until the runway deck exists this is the bonded-beam example.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
out="${RUNWAYDEM_OUT:-runs/main}"
mkdir -p "$out"
cd "$out"
np=$(nproc 2>/dev/null || echo 2); [ "$np" -gt 2 ] && np=2
mpirun -np "$np" "$OLDPWD/build/lmp" -in "$OLDPWD/examples/beam/in.beam" -log log.lammps
echo "main: outputs in $out"
grep -E "^RESULT" log.lammps || true
