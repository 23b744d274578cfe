#!/usr/bin/env bash
# Configure and build ligfoam (Release) in ${LIGFOAM_BUILD_DIR:-<repo>/build}. Incremental.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LIGFOAM_BUILD_DIR:-$root/build}
jobs=${LIGFOAM_JOBS:-$(nproc)}
mkdir -p "$build"
echo "[build] configuring in $build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log"; echo "[build] ERROR: configure failed" >&2; exit 1; }
echo "[build] building with $jobs jobs"
cmake --build "$build" -j "$jobs"
