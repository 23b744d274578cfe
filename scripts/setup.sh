#!/usr/bin/env bash
# ligfoam set-up from nothing on Debian 12 (bookworm).
#
#  1. installs every Debian package the project needs (skipped when all are present);
#  2. fetches the OpenFOAM v1912 headers from Debian's source package of the same version
#     and unpacks them into a cache outside the source tree (skipped when already there).
#
# Idempotent: a second run only checks and prints "nothing to do".
# Environment:  LIGFOAM_CACHE  cache directory (default ${XDG_CACHE_HOME:-$HOME/.cache}/ligfoam)
set -euo pipefail

say()  { printf '[setup] %s\n' "$*"; }
fail() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }

packages=(
  # toolchain
  g++ cmake make pkg-config bzip2 ca-certificates
  # the two codes, as Debian ships them
  openfoam libopenfoam liggghts libliggghts3 libliggghts-dev
  # MPI and parallel HDF5 (the Open MPI build)
  openmpi-bin libopenmpi-dev libhdf5-openmpi-dev hdf5-tools
  # C++ libraries
  libgtest-dev libgmock-dev libbenchmark-dev libeigen3-dev nlohmann-json3-dev
  libcli11-dev libfmt-dev libspdlog-dev
  # figures and HDF5 from Python (Debian's, used with /usr/bin/python3)
  python3 python3-numpy python3-h5py python3-matplotlib
  # ParaView's readers, to test that the particle snapshots' XDMF opens in them (pvbatch)
  paraview python3-paraview
)

[ -r /etc/debian_version ] || fail "this script targets Debian 12; /etc/debian_version not found"
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  say "all ${#packages[@]} Debian packages present"
else
  say "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq || fail "apt-get update failed (is Debian's archive reachable?)"
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null \
    || fail "apt-get install failed for: ${missing[*]}"
  say "packages installed"
fi

# ---- OpenFOAM v1912 headers from Debian's source package -----------------------------------
cache="${LIGFOAM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/ligfoam}"
src="$cache/OpenFOAM-v1912"
stamp="$src/.ligfoam-unpacked"
if [ -f "$stamp" ]; then
  say "OpenFOAM v1912 sources already in $src"
else
  mkdir -p "$cache"
  srclist=/etc/apt/sources.list.d/ligfoam-deb-src.sources
  if ! apt-get source --print-uris openfoam >/dev/null 2>&1; then
    say "adding a deb-src entry for bookworm main ($srclist)"
    printf '%s\n' "Types: deb-src" "URIs: http://deb.debian.org/debian" "Suites: bookworm" \
      "Components: main" "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg" \
      | $sudo tee "$srclist" >/dev/null
    $sudo apt-get update -qq || fail "apt-get update failed after adding $srclist"
  fi
  dl="$cache/download"
  mkdir -p "$dl"
  say "downloading Debian's openfoam source package into $dl"
  (cd "$dl" && apt-get source --download-only -qq openfoam >/dev/null) \
    || fail "apt-get source --download-only openfoam failed"
  tarball=$(ls "$dl"/openfoam_1912*.orig.tar.* 2>/dev/null | head -n1)
  [ -n "$tarball" ] || fail "no openfoam_1912*.orig.tar.* in $dl (Debian's openfoam is not v1912?)"
  say "unpacking $(basename "$tarball") (about 5 s)"
  tmp="$cache/unpack.$$"
  rm -rf "$tmp"; mkdir -p "$tmp"
  tar -xf "$tarball" -C "$tmp"
  top=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d | head -n1)
  [ -f "$top/src/OpenFOAM/global/argList/argList.H" ] || fail "unexpected layout in $tarball"
  rm -rf "$src"
  mv "$top" "$src"
  rm -rf "$tmp" "$dl"
  touch "$stamp"
  say "OpenFOAM v1912 sources in $src"
fi
say "done"
