#!/usr/bin/env bash
# Fetch the stock LAMMPS source (4 Feb 2025) from Debian's own source package
# and unpack it into the runwaydem cache.  Prints the source directory (the one
# holding cmake/ and src/) as its last line of standard output.
#
# The tarball is Debian's upstream tarball of the trixie `lammps` source
# package.  `apt-get source` is run with a private sources list (the machine's
# own apt configuration is never modified), the mirror is taken from the
# machine's existing apt sources, and the tarball is verified by its sha256.
#
# Environment:
#   RUNWAYDEM_CACHE   cache root (default: ${XDG_CACHE_HOME:-$HOME/.cache}/runwaydem)
#   LAMMPS_TARBALL    use this local tarball instead of downloading it
#   LAMMPS_MIRROR     Debian mirror URI to use instead of the one in apt's sources
set -euo pipefail

VERSION_DEB="20250204+dfsg.1"
TARBALL="lammps_${VERSION_DEB}.orig.tar.xz"
SHA256="3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7"
SUITE="trixie"

die() { echo "fetch-lammps: ERROR: $*" >&2; exit 1; }
log() { echo "fetch-lammps: $*" >&2; }

cache="${RUNWAYDEM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/runwaydem}"
srcroot="$cache/src"
stamp="$srcroot/lammps-${VERSION_DEB}.ok"
mkdir -p "$srcroot" || die "cannot create cache directory $srcroot (set RUNWAYDEM_CACHE to a writable place)"

find_tree() {  # print the unpacked tree (the directory with cmake/CMakeLists.txt)
  local d
  for d in "$srcroot"/lammps-*/; do
    [ -f "${d}cmake/CMakeLists.txt" ] && [ -f "${d}src/version.h" ] && { echo "${d%/}"; return 0; }
  done
  return 1
}

if [ -f "$stamp" ] && tree=$(find_tree); then
  echo "$tree"
  exit 0
fi

verify() {  # verify <file>
  local got
  got=$(sha256sum "$1" | awk '{print $1}')
  [ "$got" = "$SHA256" ] || die "sha256 of $1 is $got, expected $SHA256.
  The file is corrupt or not Debian's $TARBALL. Delete it and rerun, or point
  LAMMPS_TARBALL at a good copy, or configure with -DLAMMPS_SOURCE_DIR=<your LAMMPS tree>."
}

dl="$cache/download"
mkdir -p "$dl"
tarball="${LAMMPS_TARBALL:-$dl/$TARBALL}"

if [ -n "${LAMMPS_TARBALL:-}" ]; then
  [ -f "$LAMMPS_TARBALL" ] || die "LAMMPS_TARBALL=$LAMMPS_TARBALL does not exist"
elif [ ! -f "$tarball" ]; then
  command -v apt-get >/dev/null || die "apt-get not found: this fetch needs a Debian-like system.
  Download $TARBALL yourself and set LAMMPS_TARBALL, or configure with -DLAMMPS_SOURCE_DIR=<LAMMPS tree>."
  mirror="${LAMMPS_MIRROR:-}"
  if [ -z "$mirror" ]; then
    # deb822 sources first, then one-line sources; skip the security archive.
    mirror=$( { awk '/^URIs:/{for(i=2;i<=NF;i++) print $i}' /etc/apt/sources.list.d/*.sources 2>/dev/null;
                awk '$1=="deb"{for(i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\//) {print $i; break}}' \
                  /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null; } |
              grep -v -- '-security' | grep -i debian | head -n 1 || true)
  fi
  [ -n "$mirror" ] || die "no Debian mirror found in /etc/apt/sources.list*; set LAMMPS_MIRROR=<uri>"
  log "using Debian mirror $mirror (suite $SUITE, source package lammps)"
  apt="$cache/apt"
  mkdir -p "$apt/lists/partial" "$apt/cache/archives/partial"
  keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  opt=""
  [ -f "$keyring" ] && opt="[signed-by=$keyring] "
  echo "deb-src ${opt}$mirror $SUITE main" > "$apt/sources.list"
  aopt=(-o "Dir::Etc::SourceList=$apt/sources.list" -o "Dir::Etc::SourceParts=/dev/null"
        -o "Dir::State::Lists=$apt/lists" -o "Dir::Cache=$apt/cache")
  apt-get "${aopt[@]}" -qq update >&2 || die "apt-get update of the private source list failed (network? mirror $mirror)"
  ver=$(apt-cache "${aopt[@]}" showsrc lammps 2>/dev/null | awk '/^Version:/{print $2}' | grep -F "$VERSION_DEB" | head -n 1 || true)
  [ -n "$ver" ] || die "the mirror's $SUITE suite has no lammps source version $VERSION_DEB.
  Download $TARBALL yourself and set LAMMPS_TARBALL, or configure with -DLAMMPS_SOURCE_DIR=<LAMMPS tree>."
  log "downloading lammps=$ver source (132 MB)"
  # apt-get source exits non-zero when the .dsc is missing on the mirror, even
  # though the tarballs arrived: tolerate the exit, then check the tarball.
  (cd "$dl" && apt-get "${aopt[@]}" source --download-only "lammps=$ver" >&2) ||
    log "apt-get source exited non-zero (known: the .dsc can be missing on the mirror); checking the tarball"
  [ -f "$tarball" ] || die "apt-get source did not deliver $TARBALL into $dl"
fi

verify "$tarball"
log "sha256 ok; unpacking into $srcroot"
rm -rf "$srcroot"/lammps-*/
tar -C "$srcroot" -xf "$tarball" || die "unpacking $tarball failed"
tree=$(find_tree) || die "$tarball unpacked, but no directory with cmake/CMakeLists.txt and src/version.h in $srcroot"
touch "$stamp"
echo "$tree"
