#!/usr/bin/env bash
# The README's main job: set-up, build, then `ligfoam demo` — the whole pipeline on a reduced bed
# (case 1, 0.03 m wide, 13,922 spheres, 0.5 s): pack the bed (once; reused afterwards), the coupled
# CFD-DEM run, the wall-BC calibration, both TFM reruns (new BC and Johnson & Jackson) and the
# comparison report with figures 4-6, in run/demo-<date>-<time>/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LIGFOAM_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"
"$root/scripts/build.sh" >/dev/null
exec "$build/bin/ligfoam" demo "$@"
