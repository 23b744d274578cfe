# The ligfoamFieldSnapshots function object in twoPhaseEulerFoam on a tiny case, serial and on
# 2 ranks: HDF5 frames against the fields OpenFOAM wrote.
foreach(np 1 2)
  add_test(NAME tfmSampling.framesEqualFoamFields.np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_field_snapshots.py
            ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/lib ${LIGFOAM_TEST_OUTPUT_DIR}/tfmSampling.np${np} --np ${np}
            --solver $<TARGET_FILE:ligfoamTwoPhaseEulerFoam>)
  set_tests_properties(tfmSampling.framesEqualFoamFields.np${np} PROPERTIES LABELS integration
    ENVIRONMENT "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR}" PROCESSORS ${np} TIMEOUT 120)
endforeach()
