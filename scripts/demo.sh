#!/usr/bin/env bash
# The README's main job. For now: the smoke vertical slice of both codes, built by the one CMake
# build (later issues turn this into the end-to-end demo: coupled run, calibration, TFM reruns,
# comparison report).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LIGFOAM_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"
"$root/scripts/build.sh" >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 WM_PROJECT_DIR=/usr/share/openfoam
out="$build/demo"
mkdir -p "$out"
echo "[demo] OpenFOAM: blockMesh of the 0.15 x 0.2 x 0.01 m bed, ligfoamMeshInfo on 1 and 2 ranks"
for np in 1 2; do
  /usr/bin/python3 "$root/tests/integration/foam_mesh_info.py" "$build/foam-side/ligfoamMeshInfo" \
    "$root/cases/smoke/bedMesh" "$out/bedMesh.np$np" --np "$np"
done
echo "[demo] LIGGGHTS in-process: one 1.14 mm glass sphere in free fall for 0.1 s"
"$build/tests/integration/dem/ligfoam_dem_integration_tests" --gtest_filter='DemFreeFall.*' >"$out/demFreeFall.log" 2>&1 \
  || { cat "$out/demFreeFall.log"; echo "[demo] ERROR: DEM free fall failed" >&2; exit 1; }
grep -E '^\[  PASSED  \]' "$out/demFreeFall.log" | sed 's/^/[demo] free fall within 1e-10 m of x0 + v0 t + g t^2\/2: /'
echo "[demo] outputs and logs in $out"
