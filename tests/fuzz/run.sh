#!/usr/bin/env bash
# Fuzz the LAMMPS-output readers with libFuzzer (clang, Debian's
# libclang-rt-14-dev) under ASan + UBSan, seeded with the test fixtures.
#   tests/fuzz/run.sh [seconds=60]      crashers land in tests/fuzz/crashers/
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
secs=${1:-60}
cxx=$(command -v clang++-14 || command -v clang++ || true)
[ -n "$cxx" ] || { echo "fuzz: clang++ not found (install clang and libclang-rt-14-dev)"; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cxx" -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -I"$top/tools/lib" \
  "$here/fuzz_readers.cpp" "$top/tools/lib/lammps_io.cpp" "$top/tools/lib/table.cpp" -lz -o "$work/fuzz_readers"
mkdir -p "$work/corpus" "$here/crashers"
cp "$top"/tests/fixtures/*.* "$work/corpus/" 2>/dev/null || true
cp "$top"/tests/fixtures/runs/*/log.lammps "$work/corpus/" 2>/dev/null || true
# replay the kept crashers first (regression), then fuzz
for c in "$here"/crashers/*; do [ -f "$c" ] && "$work/fuzz_readers" "$c"; done
"$work/fuzz_readers" -max_total_time="$secs" -timeout=5 -rss_limit_mb=2048 -artifact_prefix="$here/crashers/" \
  -print_final_stats=1 "$work/corpus" 2>&1 | tail -n 15
