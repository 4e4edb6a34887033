# Sourced by the calibration drivers (dif.sh, references.sh, resistance.sh)
# once they have set `here` (their folder) and `name` (theirs, for the
# messages): --help from the header comment, the project's programs from
# the PATH (an installed runwaydem) or else the build tree, and Open MPI
# allowed to run as root (the CI machine's user).
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; }
tool() { if command -v "$1" > /dev/null; then command -v "$1"; else echo "$here/../../build/$1"; fi; }
# lmp: the LAMMPS with the project's styles, or a clear error
need_lmp() {
  lmp=$(tool lmp)
  [ -x "$lmp" ] || { echo "$name: error: no lmp on the PATH or in the build tree ($lmp)" >&2; exit 2; }
}
export OMPI_ALLOW_RUN_AS_ROOT=${OMPI_ALLOW_RUN_AS_ROOT:-1} OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}
