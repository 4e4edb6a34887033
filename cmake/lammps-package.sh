#!/usr/bin/env bash
# The seven styles as a LAMMPS package folder, flat as LAMMPS's own packages
# are: the styles of pair_styles/ and fixes/ and the core files of src/ they
# include (no LAMMPS in those), nothing of plugin/ (the plugin entry and the
# lmp driver). Dropped into a LAMMPS source tree as src/RUNWAYDEM and listed
# among cmake/CMakeLists.txt's STANDARD_PACKAGES, it builds with LAMMPS's
# CMake (-D PKG_RUNWAYDEM=on -D PKG_BPM=on -D PKG_GRANULAR=on; doc/README.md).
# The /omp variants go to DEST/OPENMP, for LAMMPS's src/OPENMP (as the other
# packages' /omp styles live there).
#   bash cmake/lammps-package.sh DEST        (DEST must not exist, or be empty)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
[ $# -eq 1 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
dest=$1
if [ -e "$dest" ] && [ -n "$(ls -A "$dest" 2> /dev/null)" ]; then
  echo "lammps-package.sh: error: $dest exists and is not empty (nothing overwritten)" >&2; exit 2
fi
mkdir -p "$dest"
cp "$top"/pair_styles/*.{h,cpp} "$top"/fixes/*.{h,cpp} "$dest"/
mkdir -p "$dest/OPENMP"
mv "$dest"/*_omp.{h,cpp} "$dest/OPENMP"/
# the core files the styles include, and the ones those include in turn
need=$(grep -ho '#include "[^"]*"' "$dest"/*.h "$dest"/*.cpp | sed 's/#include "\(.*\)"/\1/' | sort -u)
while :; do
  added=0
  for h in $need; do
    [ -e "$dest/$h" ] && continue
    [ -e "$top/src/$h" ] || continue
    cp "$top/src/$h" "$dest/"
    c=${h%.h}.cpp
    [ -e "$top/src/$c" ] && cp "$top/src/$c" "$dest/"
    added=1
  done
  [ $added = 1 ] || break
  need=$(grep -ho '#include "[^"]*"' "$dest"/*.h "$dest"/*.cpp | sed 's/#include "\(.*\)"/\1/' | sort -u)
done
cat > "$dest/README" << 'TXT'
RUNWAYDEM: bonded discrete elements for runway penetration (runwaydem).
Styles: bond bpm/mohr, pair mohr/contact, compute bpm/mohr/broken,
fix projectile, fix wall/servo, fix restart/forces, command create_bonds/gap.
Needs the BPM and GRANULAR packages. OPENMP/: the threaded variants bond
bpm/mohr/omp and pair mohr/contact/omp, for LAMMPS's src/OPENMP (they need
the OPENMP package). Documentation: the runwaydem doc/ pages.
TXT
echo "lammps-package.sh: $(ls "$dest" | grep -vc '^OPENMP$') files in $dest, $(ls "$dest/OPENMP" | wc -l) in $dest/OPENMP"
