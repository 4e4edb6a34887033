#!/usr/bin/env bash
# Regenerate the YAML references of the force-style tests from a reviewed run:
#   bash tests/force-styles/regenerate.sh [build-dir] [yaml ...]
# Each reference is rewritten by the LAMMPS tester's own -g flag (all values
# come from the run); the comment block above its '---' line (why a check is
# skipped, what the system exercises) is carried over. Review `git diff`.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../build}" 2>/dev/null && pwd) || { echo "regenerate.sh: no build folder ${1:-}" >&2; exit 2; }
shift || true
[ -d "$build/tests/force-styles" ] || { echo "regenerate.sh: no testers in $build/tests/force-styles (build first)" >&2; exit 2; }
export LAMMPS_PLUGIN_PATH=$build/plugins
yamls=("$@")
[ ${#yamls[@]} -gt 0 ] || yamls=("$here"/*.yaml)
for y in "${yamls[@]}"; do
  [ -f "$y" ] || y=$here/$(basename "$y")
  y=$(cd "$(dirname "$y")" && pwd)/$(basename "$y")
  name=$(basename "$y" .yaml)
  case $name in
    bond-*) prog=lammps_test_bond_style ;;
    pair-*) prog=lammps_test_pair_style ;;
    fix-timestep-*) prog=lammps_test_fix_timestep ;;
    *) echo "regenerate.sh: $y: unknown kind" >&2; exit 2 ;;
  esac
  tmp=$(mktemp)
  work=$(mktemp -d)
  (cd "$work" && "$build/tests/force-styles/$prog" "$y" -d "$here" -g "$tmp" > gen.log 2>&1) ||
    { tail -20 "$work/gen.log"; echo "regenerate.sh: $prog failed on $y (log: $work/gen.log)" >&2; rm -f "$tmp"; exit 1; }
  grep -q '^init_forces:\|^run_pos:' "$tmp" || { echo "regenerate.sh: $y: no reference written (prerequisites missing?)" >&2; exit 1; }
  { sed -n '/^---/q;p' "$y"; cat "$tmp"; } > "$y.new" && mv "$y.new" "$y"
  rm -f "$tmp"
  echo "regenerated $y"
done
