#!/usr/bin/env bash
# The README's test command: set-up from nothing (idempotent), build, run every test except the
# opt-in slow validation runs, and say how many of those were left out.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LIGFOAM_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
cd "$build"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 WM_PROJECT_DIR=/usr/share/openfoam
slow=$(ctest -N -L slow | sed -n 's/^Total Tests: //p')
echo "[test] running all tests but the ${slow:-0} labelled 'slow' (run those with: ctest --test-dir $build -L slow)"
ctest -LE slow --output-on-failure -j "${LIGFOAM_JOBS:-2}" "$@"
