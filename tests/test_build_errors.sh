#!/usr/bin/env bash
# The build stops with a message saying what to do on: a wrong sha256, a
# missing LAMMPS source, an unsupported LAMMPS version.
#   test_build_errors.sh <project-source-dir>
set -uo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect() {  # expect <name> <regex> <logfile> <exit code>
  if [ "$4" -eq 0 ]; then echo "FAIL $1: exited 0"; fail=1; return; fi
  # cmake wraps long messages: match on the log joined into one line
  if tr '\n' ' ' < "$3" | tr -s ' ' | grep -Eq "$2"; then echo "ok   $1"; else echo "FAIL $1: no '$2' in:"; cat "$3"; fail=1; fi
}

# 1. wrong sha256: a tarball that is not Debian's
echo "not a tarball" > "$work/bad.orig.tar.xz"
RUNWAYDEM_CACHE="$work/cache1" LAMMPS_TARBALL="$work/bad.orig.tar.xz" \
  bash "$src/cmake/fetch-lammps.sh" > "$work/sha.log" 2>&1
expect sha256 "sha256 of .* is [0-9a-f]+, expected 3671165b.*(Delete it|LAMMPS_SOURCE_DIR)" "$work/sha.log" $?

# 2. missing source tree
cmake -S "$src" -B "$work/b2" -DLAMMPS_SOURCE_DIR="$work/does-not-exist" -DRUNWAYDEM_CACHE="$work/cache2" \
  > "$work/missing.log" 2>&1
expect missing-source "is not a LAMMPS source tree.*Set LAMMPS_SOURCE_DIR" "$work/missing.log" $?

# 3. unsupported (too old) version
mkdir -p "$work/old/cmake" "$work/old/src"
echo "cmake_minimum_required(VERSION 3.16)" > "$work/old/cmake/CMakeLists.txt"
echo '#define LAMMPS_VERSION "29 Sep 2021"' > "$work/old/src/version.h"
cmake -S "$src" -B "$work/b3" -DLAMMPS_SOURCE_DIR="$work/old" -DRUNWAYDEM_CACHE="$work/cache3" \
  > "$work/old.log" 2>&1
expect old-version "LAMMPS version '29 Sep 2021'.*not supported.*4 Feb 2025 or newer" "$work/old.log" $?

exit $fail
