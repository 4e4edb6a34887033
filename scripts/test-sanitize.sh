#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the
# project's styles, lmp driver, tools and tests are instrumented (LAMMPS itself
# is the cached stock build). Leak checking runs on the tests that do not
# create LAMMPS instances: LAMMPS leaks the command objects of commands that
# end in an error, which the error-message tests provoke on purpose.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-asan -DRUNWAYDEM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build-asan --parallel "$(nproc 2>/dev/null || echo 2)"
cd build-asan
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -R "^(material|projectile_geometry|post_numerics|lammps_io|analytic_ballistic|surrogate)$"
ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure --timeout 900 "$@"
