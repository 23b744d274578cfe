"""Where ligfoam's source, build and runs are, and its programs in the build.

The entry script (build/bin/ligfoam, configured from launcher/ligfoam.in) sets LIGFOAM_ROOT and
LIGFOAM_BUILD_DIR to the trees it was built from, unless they are set already; without them (a
script that imports the package from the source tree) they are this tree and its build/.
"""
import os

ROOT = os.environ.get("LIGFOAM_ROOT", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BUILD = os.environ.get("LIGFOAM_BUILD_DIR", os.path.join(ROOT, "build"))
RUN = os.environ.get("LIGFOAM_RUN_DIR", os.path.join(ROOT, "run"))
SOLVER = os.path.join(BUILD, "foam-side", "solvers", "ligfoamCoupledFoam")
# v1912's twoPhaseEulerFoam built from its sources with the solveEnergy switch (foam-side/tfm/solver)
TFM_SOLVER = os.path.join(BUILD, "foam-side", "tfm", "ligfoamTwoPhaseEulerFoam")
CALIBRATE = os.path.join(BUILD, "analysis", "ligfoam-calibrate")
COMPARE = os.path.join(BUILD, "analysis", "ligfoam-compare")
PACK_BED = os.path.join(BUILD, "dem-side", "ligfoam-pack-bed")
DEM_CHECK = os.path.join(BUILD, "dem-side", "ligfoam-dem-check")
UMF = os.path.join(BUILD, "coupling", "ligfoam-umf")
FULL_BED_WIDTH = 0.15  # the paper's (cases/case1.toml), where the packed bed is run/packedBed
