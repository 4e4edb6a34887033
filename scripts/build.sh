#!/usr/bin/env bash
# Configure and build runwaydem in ./build (stock LAMMPS is built once and
# cached in ${RUNWAYDEM_CACHE:-~/.cache/runwaydem}).  Extra arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$jobs"
