# ligfoam's tests, in four tiers (ctest labels):
#   unit         no OpenFOAM, no LIGGGHTS; fast
#   integration  each needs OpenFOAM or LIGGGHTS; every LIGGGHTS test runs in its own process
#   regression   short coupled runs against stored figures
#   validation   physics against independent references; the slow ones also carry `slow` and
#                are opt-in: `ctest -L slow` (the default test command excludes them and says so)
set(LIGFOAM_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY "${LIGFOAM_TEST_OUTPUT_DIR}")

# gtest targets with MPI_Init in main (LIGGGHTS, parallel HDF5)
add_library(ligfoam_mpi_gtest_main STATIC support/MpiGtestMain.cpp)
target_link_libraries(ligfoam_mpi_gtest_main PUBLIC GTest::gtest MPI::MPI_CXX)

# ---- unit ---------------------------------------------------------------------------------
add_executable(ligfoam_unit_tests
  unit/BeetstraDragTest.cpp
  unit/DragLawTest.cpp
  unit/PolydisperseDragTest.cpp
  unit/ParticleCellExchangeTest.cpp
  unit/ExchangeWeightsBlocksTest.cpp
  unit/CartesianMultigridTest.cpp
  unit/VoidFractionTest.cpp
  unit/MinimumFluidizationTest.cpp)
target_link_libraries(ligfoam_unit_tests PRIVATE ligfoam::coupling ligfoam::numerics GTest::gtest_main ligfoam::warnings)
gtest_discover_tests(ligfoam_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# ---- static (labelled unit: cheap, no third-party code runs) -------------------------------
set(_lig_inc "/usr/include/liggghts")
if(LIGGGHTS_INCLUDE_DIR)
  set(_lig_inc "${LIGGGHTS_INCLUDE_DIR}")
endif()
set(_foam_src "")
if(OpenFOAM_SOURCE_DIR AND EXISTS "${OpenFOAM_SOURCE_DIR}")
  set(_foam_src "${OpenFOAM_SOURCE_DIR}")
endif()
add_test(NAME layering.noThirdPartyHeadersInCore
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/static/check_layering.py
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/compile_commands.json ${_lig_inc} ${_foam_src})
add_test(NAME layering.checkerCatchesPlantedIncludes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/static/check_layering.py --self-test
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/compile_commands.json ${_lig_inc} ${_foam_src})
set_tests_properties(layering.noThirdPartyHeadersInCore layering.checkerCatchesPlantedIncludes
  PROPERTIES LABELS unit)

# ---- integration: OpenFOAM ------------------------------------------------------------------
if(LIGFOAM_WITH_OPENFOAM)
  foreach(np 1 2)
    add_test(NAME foam.meshInfo.np${np}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/foam_mesh_info.py
              $<TARGET_FILE:ligfoamMeshInfo> ${PROJECT_SOURCE_DIR}/cases/smoke/bedMesh
              ${LIGFOAM_TEST_OUTPUT_DIR}/meshInfo.np${np} --np ${np})
    set_tests_properties(foam.meshInfo.np${np} PROPERTIES LABELS integration
      ENVIRONMENT "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR}" PROCESSORS ${np})
  endforeach()
endif()

# ---- per-area test folders, each with its own CMakeLists.txt --------------------------------
# Areas that need OpenFOAM are left out of a build without it (LIGFOAM_WITH_OPENFOAM=OFF); the
# LIGGGHTS parts of integration/dem guard themselves.
set(_areas_core unit/analysis unit/geometry unit/dem unit/compare integration/dem)
set(_areas_openfoam integration/tfm integration/tfm-sampling integration/solver validation)
set(_areas ${_areas_core})
if(LIGFOAM_WITH_OPENFOAM AND LIGFOAM_WITH_LIGGGHTS)
  list(APPEND _areas ${_areas_openfoam})
endif()
foreach(area IN LISTS _areas)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()

# The core configures without OpenFOAM and LIGGGHTS (the README promises it): configure-only check.
add_test(NAME build.coreOnlyConfigures
  COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/core-only
          -DLIGFOAM_WITH_OPENFOAM=OFF -DLIGFOAM_WITH_LIGGGHTS=OFF)
set_tests_properties(build.coreOnlyConfigures PROPERTIES LABELS unit)

# ---- the distributed exchange: unit (MPI only), on 1, 2 and 3 ranks, matched and mismatched --
add_executable(ligfoam_exchange_tests unit/DistributedExchangeTest.cpp)
target_link_libraries(ligfoam_exchange_tests PRIVATE ligfoam::coupling ligfoam_mpi_gtest_main ligfoam::warnings)
foreach(variant "1;x" "2;x" "2;y" "3;y")
  list(GET variant 0 np)
  list(GET variant 1 split)
  add_test(NAME exchange.distributed.np${np}.dem${split}
    COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}
            $<TARGET_FILE:ligfoam_exchange_tests>)
  set_tests_properties(exchange.distributed.np${np}.dem${split} PROPERTIES LABELS unit
    ENVIRONMENT "LIGFOAM_DEM_SPLIT=${split}" PROCESSORS ${np})
endforeach()

# ---- the ligfoam launcher: checks without running -------------------------------------------
# `check` also wants the packed bed: a run directory with a (placeholder) one, and one without.
set(_check_run "${LIGFOAM_TEST_OUTPUT_DIR}/launcher-check")
add_test(NAME launcher.check.setUpRunDir
  COMMAND ${Python3_EXECUTABLE} -c "import json,os,sys; d=os.path.join(sys.argv[1],'packedBed'); os.makedirs(d,exist_ok=True); open(os.path.join(d,'packedBed.restart'),'a').close(); json.dump({'particles': 69611, 'particleDiameter_m': 1.14e-3, 'particleDensity_kg_per_m3': 2500.0, 'box_m': [0.15, 0.2, 0.01]}, open(os.path.join(d,'packedBed.json'),'w'))" ${_check_run})
set_tests_properties(launcher.check.setUpRunDir PROPERTIES LABELS unit FIXTURES_SETUP launcherRunDir)
# A command whose exit status and output are both required (tests/support/expect_output.py).
function(ligfoam_expect_test name)
  cmake_parse_arguments(E "" "EXIT" "REGEX;COMMAND;PROPERTIES" ${ARGN})
  set(_regex)
  foreach(r IN LISTS E_REGEX)
    list(APPEND _regex --regex "${r}")
  endforeach()
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_output.py --exit ${E_EXIT} ${_regex}
            -- ${E_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS unit ${E_PROPERTIES})
endfunction()

set(_ligfoam ${PROJECT_BINARY_DIR}/bin/ligfoam)
ligfoam_expect_test(launcher.check.validCase EXIT 0 REGEX "ligfoam check case3: no problems"
  COMMAND ${_ligfoam} check case3
  PROPERTIES FIXTURES_REQUIRED launcherRunDir ENVIRONMENT "LIGFOAM_RUN_DIR=${_check_run}")
ligfoam_expect_test(launcher.check.missingPackedBed EXIT 1
  REGEX "no packed bed .*/packedBed-w0.05/packedBed.restart: make it with ligfoam pack-bed --width 0.05"
  COMMAND ${_ligfoam} check case1 --width 0.05
  PROPERTIES FIXTURES_REQUIRED launcherRunDir ENVIRONMENT "LIGFOAM_RUN_DIR=${_check_run}")
ligfoam_expect_test(launcher.check.cfdStepNotWholeDemSteps EXIT 1
  REGEX "case: CFD step 0.0001 s is 33.3333 DEM steps of 3e-06 s; it must be a whole number >= 1 of them"
        "case: snapshot rate 50 Hz with DEM step 3e-06 s: the interval is 6666.67 DEM steps"
  COMMAND $<TARGET_FILE:ligfoam-dem-check> --where case --cfd-time-step 1e-4 --snapshot-rate 50 timeStep=3e-6)
ligfoam_expect_test(launcher.check.caseNameWithSpace EXIT 1
  REGEX "case name 'case 1': use letters, digits, '_', '.', '-' only \\(no spaces or quotes\\)"
  COMMAND ${_ligfoam} check "case 1")
add_test(NAME launcher.check.everyDemProblemMessages
  COMMAND ${Python3_EXECUTABLE} -c "import subprocess,sys; r=subprocess.run(sys.argv[1:],capture_output=True,text=True); e=r.stderr.splitlines(); ok=r.returncode==1 and len(e)==2 and e[0].startswith(\"broken: unknown DEM key 'kn'\") and e[1]=='broken: restitution = 1.5: must be in (0, 1] (a linear dashpot cannot give e = 0)'; print(r.stderr); sys.exit(0 if ok else 1)"
          $<TARGET_FILE:ligfoam-dem-check> --where broken restitution=1.5 kn=1)
set_tests_properties(launcher.check.everyDemProblemMessages PROPERTIES LABELS unit)
ligfoam_expect_test(launcher.run.resumeWithoutRunDir EXIT 1
  REGEX "--resume: no run directory .*/no-such-run \\(--out names it\\)"
  COMMAND ${_ligfoam} run case1 --resume --out ${_check_run}/no-such-run)
ligfoam_expect_test(launcher.run.resumeWithoutCheckpoint EXIT 1
  REGEX "no checkpoint .*checkpoint/latest.json.*start it again without --resume"
  COMMAND ${_ligfoam} run case1 --resume --out ${_check_run}
  PROPERTIES FIXTURES_REQUIRED launcherRunDir)
# Bad flags are usage errors (exit 2) before anything runs, naming the flag, the value and the range.
# (a bracket in a REGEX would break the CMake list: "." stands for the interval brackets)
ligfoam_expect_test(launcher.run.badRankCount EXIT 2 REGEX "argument --np: 0: must be at least 1"
  COMMAND ${_ligfoam} run case1 --np 0)
ligfoam_expect_test(launcher.reproduce.badRankCount EXIT 2 REGEX "argument --np: 0: must be at least 1"
  COMMAND ${_ligfoam} reproduce case1 --np 0)
ligfoam_expect_test(launcher.run.negativeEndTime EXIT 2 REGEX "argument --end-time: -1: must be in .0, 10000. s"
  COMMAND ${_ligfoam} run case1 --end-time -1)
ligfoam_expect_test(launcher.packBed.zeroWidth EXIT 2 REGEX "argument --width: 0: must be in .0, 1. m"
  COMMAND ${_ligfoam} pack-bed --width 0)
ligfoam_expect_test(launcher.check.negativeWidth EXIT 2 REGEX "argument --width: -0.1: must be in .0, 1. m"
  COMMAND ${_ligfoam} check case1 --width -0.1)
ligfoam_expect_test(launcher.reproduce.badBlockFrames EXIT 2 REGEX "argument --block-frames: 'x' is not an integer"
  COMMAND ${_ligfoam} reproduce case1 --block-frames x)
# A packed bed whose record differs from the run's bed (here its particle diameter) is refused,
# naming both values.
add_test(NAME launcher.check.otherPackedBed.setUp
  COMMAND ${Python3_EXECUTABLE} -c "import json,os,sys; d=os.path.join(sys.argv[1],'packedBed'); os.makedirs(d,exist_ok=True); open(os.path.join(d,'packedBed.restart'),'a').close(); json.dump({'particles': 69611, 'particleDiameter_m': 1.5e-3, 'particleDensity_kg_per_m3': 2500.0, 'box_m': [0.15, 0.2, 0.01]}, open(os.path.join(d,'packedBed.json'),'w'))" ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-other-bed)
set_tests_properties(launcher.check.otherPackedBed.setUp PROPERTIES LABELS unit FIXTURES_SETUP otherPackedBed)
ligfoam_expect_test(launcher.check.otherPackedBed EXIT 1
  REGEX "packedBed.json: particleDiameter_m = 0.0015, but this case.s bed needs 0.00114"
  COMMAND ${_ligfoam} check case1
  PROPERTIES FIXTURES_REQUIRED otherPackedBed ENVIRONMENT "LIGFOAM_RUN_DIR=${LIGFOAM_TEST_OUTPUT_DIR}/launcher-other-bed")
ligfoam_expect_test(launcher.run.otherPackedBed EXIT 1
  REGEX "the packed bed is not this run.s:.*particleDiameter_m = 0.0015, but this case.s bed needs 0.00114"
  COMMAND ${_ligfoam} run case1 --out ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-other-bed/run
  PROPERTIES FIXTURES_REQUIRED otherPackedBed ENVIRONMENT "LIGFOAM_RUN_DIR=${LIGFOAM_TEST_OUTPUT_DIR}/launcher-other-bed")
# Case files: bad ones refused with every problem at once, a user's own file read as it should.
add_test(NAME launcher.caseFiles
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/launcher/case_files.py ${_ligfoam}
          ${PROJECT_SOURCE_DIR} ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-case-files)
# (in-process: the package finds ligfoam-umf in this build, wherever it is)
set_tests_properties(launcher.caseFiles PROPERTIES LABELS unit ENVIRONMENT "LIGFOAM_BUILD_DIR=${PROJECT_BINARY_DIR}")
# The launcher's argument handling in-process: types, pass-through options, defaults, the packed-bed check.
add_test(NAME launcher.cliArguments
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/launcher/cli_arguments.py ${PROJECT_SOURCE_DIR}
          ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-cli-arguments)
set_tests_properties(launcher.cliArguments PROPERTIES LABELS unit ENVIRONMENT "LIGFOAM_BUILD_DIR=${PROJECT_BINARY_DIR}")
# The comparison's parts as a run goes on: edges, windows, which parts are kept or summed again.
add_test(NAME launcher.compareParts
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/launcher/compare_parts.py ${PROJECT_SOURCE_DIR}
          ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-compare-parts)
set_tests_properties(launcher.compareParts PROPERTIES LABELS unit ENVIRONMENT "LIGFOAM_BUILD_DIR=${PROJECT_BINARY_DIR}")
# The TFM wall conditions as data: each variant consistent with its files, the names, a plan's walls.
add_test(NAME launcher.walls
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/launcher/walls.py ${PROJECT_SOURCE_DIR}
          ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-walls)
set_tests_properties(launcher.walls PROPERTIES LABELS unit ENVIRONMENT "LIGFOAM_BUILD_DIR=${PROJECT_BINARY_DIR}")
# The TFM case writer: the case file's ranges, its command line writing the function's case, refusals.
add_test(NAME launcher.tfmWriter
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/launcher/tfm_writer.py ${PROJECT_SOURCE_DIR}
          ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-tfm-writer)
set_tests_properties(launcher.tfmWriter PROPERTIES LABELS unit ENVIRONMENT "LIGFOAM_BUILD_DIR=${PROJECT_BINARY_DIR}")
# The coupled case writer: its command line writing the function's case, the DEM values, refusals.
add_test(NAME launcher.coupledWriter
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/launcher/coupled_writer.py ${PROJECT_SOURCE_DIR}
          ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-coupled-writer)
set_tests_properties(launcher.coupledWriter PROPERTIES LABELS unit ENVIRONMENT "LIGFOAM_BUILD_DIR=${PROJECT_BINARY_DIR}")
# A wall-BC file without A, B and Z is refused before a case is made (it failed inside twoPhaseEulerFoam).
add_test(NAME launcher.tfm.wallBcWithoutCoefficients.setUp
  COMMAND ${Python3_EXECUTABLE} -c "import sys; open(sys.argv[1], 'w').write('A 0.5;\\n// no B, no Z\\n')"
          ${LIGFOAM_TEST_OUTPUT_DIR}/notAWallCalibration)
set_tests_properties(launcher.tfm.wallBcWithoutCoefficients.setUp PROPERTIES LABELS unit FIXTURES_SETUP badWallBc)
ligfoam_expect_test(launcher.tfm.wallBcWithoutCoefficients EXIT 1
  REGEX "--wall-bc .*notAWallCalibration: no numeric B, Z entries"
  COMMAND ${_ligfoam} tfm case1 --wall-bc ${LIGFOAM_TEST_OUTPUT_DIR}/notAWallCalibration
          --out ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-tfm-bad-wall-bc
  PROPERTIES FIXTURES_REQUIRED badWallBc)

# ---- the launcher end to end: pack a 0.01 m bed, then `ligfoam pipeline` for 0.2 s (about 1 min)
if(LIGFOAM_WITH_OPENFOAM AND LIGFOAM_WITH_LIGGGHTS)
  add_test(NAME launcher.pipelineSmoke
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/launcher/pipeline_smoke.py
            ${PROJECT_BINARY_DIR}/bin/ligfoam ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-pipeline)
  set_tests_properties(launcher.pipelineSmoke PROPERTIES LABELS integration PROCESSORS 2 TIMEOUT 900
                       FIXTURES_SETUP userBedPipeline)
  # The regression tier: that pipeline's key numbers against committed values, within what a
  # round-off-seeded divergence moves them in 0.2 s (tests/regression/pipeline_regression.py)
  add_test(NAME regression.userBedPipeline
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/pipeline_regression.py check
            ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-pipeline/my_bed-pipeline
            ${CMAKE_CURRENT_SOURCE_DIR}/regression/pipeline_reference.json)
  set_tests_properties(regression.userBedPipeline PROPERTIES LABELS regression FIXTURES_REQUIRED userBedPipeline)
  # the particle snapshots' XDMF sidecar in ParaView's XDMF Reader (Debian's paraview, pvbatch)
  find_program(PVBATCH pvbatch)
  if(PVBATCH)
    add_test(NAME snapshots.xdmfInParaView
      COMMAND ${PVBATCH} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/integration/xdmf/paraview_readers.py
              ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-pipeline/my_bed-pipeline/coupled/particles.xdmf)
    set_tests_properties(snapshots.xdmfInParaView PROPERTIES LABELS integration FIXTURES_REQUIRED userBedPipeline)
  endif()
  # compare.json of an earlier version (snake_case keys) reads as this one's
  add_test(NAME compare.oldKeyStyleReads
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/compare/compare_json_compat.py ${PROJECT_SOURCE_DIR}
            ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-pipeline/my_bed-pipeline/compare/compare.json
            ${LIGFOAM_TEST_OUTPUT_DIR}/compare-old-keys)
  set_tests_properties(compare.oldKeyStyleReads PROPERTIES LABELS unit FIXTURES_REQUIRED userBedPipeline)
  # `ligfoam reproduce` on a 0.01 m bed: stages in order, killed and continued, extended, refusals,
  # the export and the results check on it (about 5 min)
  add_test(NAME launcher.reproduceGlue
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/launcher/reproduce_glue.py
            ${PROJECT_BINARY_DIR}/bin/ligfoam ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-reproduce
            ${CMAKE_CURRENT_SOURCE_DIR}/results/check_results.py)
  set_tests_properties(launcher.reproduceGlue PROPERTIES LABELS integration PROCESSORS 2 TIMEOUT 1500)
  # Another packing of a bed (--packing-seed): pack-bed, and a reproduction from it (~30 s)
  add_test(NAME launcher.packingSeed
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/launcher/packing_seed.py
            ${PROJECT_BINARY_DIR}/bin/ligfoam ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-packing-seed)
  set_tests_properties(launcher.packingSeed PROPERTIES LABELS integration TIMEOUT 600)
  add_test(NAME launcher.tfmCaseParameters
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/launcher/tfm_case_parameters.py
            ${PROJECT_BINARY_DIR}/bin/ligfoam ${LIGFOAM_TEST_OUTPUT_DIR}/launcher-tfm-cases)
  set_tests_properties(launcher.tfmCaseParameters PROPERTIES LABELS integration ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")
endif()

# ---- the committed reproductions (results/paper): files, keys, provenance, the README's figures
add_test(NAME results.committed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/results/check_results.py
          ${PROJECT_SOURCE_DIR}/results/paper)
set_tests_properties(results.committed PROPERTIES LABELS results)

# figure 3 across the cases (analysis/scripts/figure3.py): its three rules on synthetic exports
add_test(NAME analysis.figure3Rules
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/analysis/figure3_rules.py ${PROJECT_SOURCE_DIR}
          ${LIGFOAM_TEST_OUTPUT_DIR}/figure3-rules)
set_tests_properties(analysis.figure3Rules PROPERTIES LABELS unit)

# paper_findings.py's rules with Welch intervals: a difference inside its interval is none
add_test(NAME analysis.paperFindingsIntervals
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/analysis/paper_findings_intervals.py ${PROJECT_SOURCE_DIR}
          ${LIGFOAM_TEST_OUTPUT_DIR}/paper-findings-intervals)
set_tests_properties(analysis.paperFindingsIntervals PROPERTIES LABELS unit)

# wall_ranking.py's rule for the wall condition closest to the DEM, on made-up Welch intervals
add_test(NAME analysis.wallRanking
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/analysis/wall_ranking.py ${PROJECT_SOURCE_DIR})
set_tests_properties(analysis.wallRanking PROPERTIES LABELS unit)

# tests/validation/tfm_controls.py's statistics (t quantiles, the Welch check's size and power)
add_test(NAME analysis.tfmControlsStatistics
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/analysis/tfm_controls_stats.py ${PROJECT_SOURCE_DIR})
set_tests_properties(analysis.tfmControlsStatistics PROPERTIES LABELS unit TIMEOUT 300)
