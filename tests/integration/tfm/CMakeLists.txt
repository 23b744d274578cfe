# Integration tests of foam-side/tfm: the calibrated wall slip, the Beetstra drag for
# twoPhaseEulerFoam, and short twoPhaseEulerFoam runs of the bed case with both loaded.
set(_tfm_out "${LIGFOAM_TEST_OUTPUT_DIR}/tfm")
file(MAKE_DIRECTORY "${_tfm_out}")
set(_tfm_env "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR}")

# ---- the wall patch field on a 4 x 2 x 3 mesh ---------------------------------------------
add_executable(ligfoamTfmWallSlipTest ligfoamTfmWallSlipTest.C)
set_source_files_properties(ligfoamTfmWallSlipTest.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTfmWallSlipTest INCLUDES src/finiteVolume src/meshTools
                LIBS finiteVolume meshTools)
target_link_libraries(ligfoamTfmWallSlipTest PRIVATE ligfoamTfmWallSlip ligfoam::warnings)

add_test(NAME tfm.wallSlip.mesh
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tfm_case.py mesh
          ${CMAKE_CURRENT_SOURCE_DIR}/wallSlipCase ${_tfm_out}/wallSlipCase)
set_tests_properties(tfm.wallSlip.mesh PROPERTIES LABELS integration
  ENVIRONMENT "${_tfm_env}" FIXTURES_SETUP tfmWallSlipMesh)
foreach(check valueFraction counters roundTrip errors)
  add_test(NAME tfm.wallSlip.${check}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tfm_case.py check
            $<TARGET_FILE:ligfoamTfmWallSlipTest> ${_tfm_out}/wallSlipCase ${check})
  set_tests_properties(tfm.wallSlip.${check} PROPERTIES LABELS integration
    ENVIRONMENT "${_tfm_env}" FIXTURES_REQUIRED tfmWallSlipMesh)
endforeach()

# ---- Beetstra drag against the coupling core ----------------------------------------------
add_executable(ligfoamTfmBeetstraTest ligfoamTfmBeetstraTest.C)
set_source_files_properties(ligfoamTfmBeetstraTest.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTfmBeetstraTest
  INCLUDES ${LIGFOAM_TFM_INCLUDES}
  RAW_INCLUDES ${LIGFOAM_TFM_RAW_INCLUDES}
  # an executable must resolve libcompressibleTwoPhaseSystem's turbulence symbols too
  LIBS ${LIGFOAM_TFM_LIBS} phaseCompressibleTurbulenceModels turbulenceModels
       compressibleTurbulenceModels incompressibleTransportModels fvOptions sampling)
target_link_libraries(ligfoamTfmBeetstraTest PRIVATE ligfoamTfmBeetstraDrag ligfoam::coupling
                      ligfoam::warnings)
add_test(NAME tfm.beetstra.kernel
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/support/expect_output.py --exit 0 --regex "PASS kernel"
          -- $<TARGET_FILE:ligfoamTfmBeetstraTest> -check kernel)
set_tests_properties(tfm.beetstra.kernel PROPERTIES LABELS integration ENVIRONMENT "${_tfm_env}")

add_test(NAME tfm.beetstra.K
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tfm_case.py check
          $<TARGET_FILE:ligfoamTfmBeetstraTest> ${_tfm_out}/run.newBC.np1 K)
set_tests_properties(tfm.beetstra.K PROPERTIES LABELS integration
  ENVIRONMENT "${_tfm_env}" FIXTURES_REQUIRED tfmRun.newBC.np1)

# ---- the fvOption that takes J2 out of the Theta equation: a one-cell homogeneous suspension
#      against the Theta ODE without and with J2 (about 30 s)
add_test(NAME tfm.thetaSlipProduction
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/theta_source.py ${PROJECT_SOURCE_DIR}/cases/tfm/make_case.py
          ${CMAKE_BINARY_DIR}/lib ${_tfm_out}/thetaSlipProduction $<TARGET_FILE:ligfoamTwoPhaseEulerFoam>)
set_tests_properties(tfm.thetaSlipProduction PROPERTIES LABELS integration ENVIRONMENT "${_tfm_env}" TIMEOUT 300)

# ---- short twoPhaseEulerFoam runs of cases/tfm with both libraries (15 x 20 x 3 cells) ------
foreach(variant newBC JJ LB)
  foreach(np 1 2)
    add_test(NAME tfm.run.${variant}.np${np}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tfm_case.py run
              ${PROJECT_SOURCE_DIR}/cases/tfm/make_case.py ${variant}
              ${_tfm_out}/run.${variant}.np${np} ${CMAKE_BINARY_DIR}/lib ${np} 10
              $<TARGET_FILE:ligfoamTwoPhaseEulerFoam>)
    set_tests_properties(tfm.run.${variant}.np${np} PROPERTIES LABELS integration
      ENVIRONMENT "${_tfm_env}" PROCESSORS ${np} FIXTURES_SETUP tfmRun.${variant}.np${np}
      TIMEOUT 120)
  endforeach()
endforeach()

# ---- ligfoamTwoPhaseEulerFoam: solveEnergy no exact, the build equal to stock to round-off,
#      and a thermo whose T matters refused (about 20 s)
add_test(NAME tfm.solverIdentity
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/solver_identity.py ${PROJECT_SOURCE_DIR}/cases/tfm/make_case.py
          ${CMAKE_BINARY_DIR}/lib ${_tfm_out}/solverIdentity $<TARGET_FILE:ligfoamTwoPhaseEulerFoam>)
set_tests_properties(tfm.solverIdentity PROPERTIES LABELS integration ENVIRONMENT "${_tfm_env}" TIMEOUT 300)

# ---- the Li & Benyahia wall patches in the LB run's case: closed forms face by face and the
#      wall-shear and Theta flux balances of Johnson & Jackson with their phi(r)
add_executable(ligfoamTfmLiBenyahiaTest ligfoamTfmLiBenyahiaTest.C)
set_source_files_properties(ligfoamTfmLiBenyahiaTest.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTfmLiBenyahiaTest
  INCLUDES ${LIGFOAM_TFM_INCLUDES}
  RAW_INCLUDES ${LIGFOAM_TFM_RAW_INCLUDES}
  LIBS ${LIGFOAM_TFM_LIBS} phaseCompressibleTurbulenceModels turbulenceModels
       compressibleTurbulenceModels incompressibleTransportModels fvOptions sampling)
target_include_directories(ligfoamTfmLiBenyahiaTest PRIVATE ${PROJECT_SOURCE_DIR}/analysis/include)
target_link_libraries(ligfoamTfmLiBenyahiaTest PRIVATE ligfoamTfmLiBenyahia ligfoam::warnings)
foreach(check slip theta)
  add_test(NAME tfm.liBenyahia.${check}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tfm_case.py check
            $<TARGET_FILE:ligfoamTfmLiBenyahiaTest> ${_tfm_out}/run.LB.np1 ${check})
  set_tests_properties(tfm.liBenyahia.${check} PROPERTIES LABELS integration
    ENVIRONMENT "${_tfm_env}" FIXTURES_REQUIRED tfmRun.LB.np1)
endforeach()
