# ligfoamCoupledFoam's user errors (couplingProperties, controlDict, mesh) and a 3D mesh map.
if(NOT TARGET ligfoamCoupledFoam)
  return()
endif()

# staticMeshReconstruct on a skewed mesh against the exact answer (tfm_case.py: copy + blockMesh,
# then the app's "PASS <check>").
add_executable(ligfoamReconstructTest ligfoamReconstructTest.C)
set_source_files_properties(ligfoamReconstructTest.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamReconstructTest INCLUDES src/finiteVolume src/meshTools
                LIBS finiteVolume meshTools)
target_link_libraries(ligfoamReconstructTest PRIVATE ligfoamStaticMeshReconstruct ligfoam::warnings)
set(_case_py ${PROJECT_SOURCE_DIR}/tests/integration/tfm/tfm_case.py)
add_test(NAME solver.reconstruct.mesh
  COMMAND ${Python3_EXECUTABLE} ${_case_py} mesh ${CMAKE_CURRENT_SOURCE_DIR}/skewedHexCase
          ${LIGFOAM_TEST_OUTPUT_DIR}/solver-reconstruct)
set_tests_properties(solver.reconstruct.mesh PROPERTIES LABELS integration
  ENVIRONMENT "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR}" FIXTURES_SETUP skewedHexMesh)
add_test(NAME solver.reconstruct.uniform
  COMMAND ${Python3_EXECUTABLE} ${_case_py} check $<TARGET_FILE:ligfoamReconstructTest>
          ${LIGFOAM_TEST_OUTPUT_DIR}/solver-reconstruct uniform)
set_tests_properties(solver.reconstruct.uniform PROPERTIES LABELS integration
  ENVIRONMENT "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR}" FIXTURES_REQUIRED skewedHexMesh)
set(_solver_out "${LIGFOAM_TEST_OUTPUT_DIR}/solver-inputs")
file(MAKE_DIRECTORY "${_solver_out}")
foreach(check unknownKey unknownDemKey range demRange enum dragModel missingRestart schedule
              snapshotRate adjustTimeStep graded boxMismatch outside everyProblem checkOnly courant courantRange checkpointRange mesh3d)
  add_test(NAME solver.inputs.${check}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/solver_inputs.py
            $<TARGET_FILE:ligfoamCoupledFoam> ${PROJECT_SOURCE_DIR}/cases/coupled/make_case.py
            ${OpenFOAM_BLOCKMESH} ${_solver_out} ${check})
  set_tests_properties(solver.inputs.${check} PROPERTIES LABELS integration
    ENVIRONMENT "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR}" TIMEOUT 120)
endforeach()

# Coupled runs on the column packed bed of the coupled validation (fixture coupledColumnBed), one
# test per check of solver_<group>.py, up to 2 ranks each.
function(ligfoam_column_bed_tests group)
  foreach(check IN LISTS ARGN)
    add_test(NAME solver.${group}.${check}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/solver_${group}.py ${check}
              --solver $<TARGET_FILE:ligfoamCoupledFoam>
              --make-case ${PROJECT_SOURCE_DIR}/cases/coupled/make_case.py
              --blockmesh ${OpenFOAM_BLOCKMESH} --mpiexec ${MPIEXEC_EXECUTABLE}
              --restart ${LIGFOAM_TEST_OUTPUT_DIR}/validation-coupled/column/packedBed/packedBed.restart
              --work ${LIGFOAM_TEST_OUTPUT_DIR}/solver-${group}/${check})
    set_tests_properties(solver.${group}.${check} PROPERTIES LABELS integration PROCESSORS 2
      FIXTURES_REQUIRED coupledColumnBed
      ENVIRONMENT "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
      TIMEOUT 300)
  endforeach()
endfunction()

# Under mpirun: 1 vs 2 ranks with matched and mismatched decompositions, and a dynamic
# 2-rank run; the serial pressure solver refused on a decomposed case.
ligfoam_column_bed_tests(parallel equality dynamic pressureSolver)
# Crash safety: kill -9 at a random moment and -resume, on 1 and 2 ranks, against an
# uninterrupted run (bitwise), also with a checkpoint every second write; the resume errors; a NaN
# in a checkpoint.
ligfoam_column_bed_tests(resume kill1 kill2 killSparse noCheckpoint wrongRanks nanGas)
