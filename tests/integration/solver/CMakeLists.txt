# ligfoamCoupledFoam's user errors (couplingProperties, controlDict, mesh) and a 3D mesh map.
if(NOT TARGET ligfoamCoupledFoam)
  return()
endif()
set(_solver_out "${LIGFOAM_TEST_OUTPUT_DIR}/solver-inputs")
file(MAKE_DIRECTORY "${_solver_out}")
foreach(check unknownKey unknownDemKey range demRange enum dragModel missingRestart schedule
              snapshotRate adjustTimeStep graded boxMismatch outside mesh3d)
  add_test(NAME solver.inputs.${check}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/solver_inputs.py
            $<TARGET_FILE:ligfoamCoupledFoam> ${PROJECT_SOURCE_DIR}/cases/coupled/make_case.py
            ${OpenFOAM_BLOCKMESH} ${_solver_out} ${check})
  set_tests_properties(solver.inputs.${check} PROPERTIES LABELS integration
    ENVIRONMENT "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR}" TIMEOUT 120)
endforeach()
