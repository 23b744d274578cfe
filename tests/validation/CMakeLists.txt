# Validation of the coupled CFD-DEM solver against independent references
# (tests/validation/beetstra_reference.py: Beetstra drag, 1D fixed bed, settling ODE, U_mf).
# Label validation; the U_mf sweep also carries `slow` (opt-in: ctest -L slow).
if(NOT TARGET ligfoamCoupledFoam)
  return()
endif()
set(_val_out "${LIGFOAM_TEST_OUTPUT_DIR}/validation-coupled")
set(_val_py ${CMAKE_CURRENT_SOURCE_DIR}/coupled_validation.py)
set(_val_args
  --solver $<TARGET_FILE:ligfoamCoupledFoam>
  --make-case ${PROJECT_SOURCE_DIR}/cases/coupled/make_case.py
  --blockmesh ${OpenFOAM_BLOCKMESH}
  --pack-bed $<TARGET_FILE:ligfoam-pack-bed>)
set(_val_env "WM_PROJECT_DIR=${OpenFOAM_PROJECT_DIR}")

# The small packed bed (2320 spheres in a 0.01 x 0.01 m column, ~20 s), shared by fixedBed and budget.
add_test(NAME validation.coupled.pack
  COMMAND ${Python3_EXECUTABLE} ${_val_py} pack ${_val_args} --work ${_val_out}/column)
set_tests_properties(validation.coupled.pack PROPERTIES LABELS validation
  ENVIRONMENT "${_val_env}" FIXTURES_SETUP coupledColumnBed TIMEOUT 300)

foreach(check fixedBed fixedBedGidaspow fixedBedDiFelice budget gasSources)
  add_test(NAME validation.coupled.${check}
    COMMAND ${Python3_EXECUTABLE} ${_val_py} ${check} ${_val_args} --work ${_val_out}/column)
  set_tests_properties(validation.coupled.${check} PROPERTIES LABELS validation
    ENVIRONMENT "${_val_env}" FIXTURES_REQUIRED coupledColumnBed TIMEOUT 300)
endforeach()

# U_mf in CI: the up branch alone on the same column (6 holds of 0.2 s, ~4 min on a free core),
# each drag law against the structure's network of its own closed form (umf_offset.py), 1 %
foreach(law "" Gidaspow DiFelice)
  add_test(NAME validation.coupled.umfUp${law}
    COMMAND ${Python3_EXECUTABLE} ${_val_py} umfUp${law} ${_val_args} --work ${_val_out}/column)
  set_tests_properties(validation.coupled.umfUp${law} PROPERTIES LABELS validation
    ENVIRONMENT "${_val_env}" FIXTURES_REQUIRED coupledColumnBed TIMEOUT 900)
endforeach()

foreach(check settling dragReaction terminal terminalSteady hydrostatic)
  add_test(NAME validation.coupled.${check}
    COMMAND ${Python3_EXECUTABLE} ${_val_py} ${check} ${_val_args} --work ${_val_out}/${check})
  set_tests_properties(validation.coupled.${check} PROPERTIES LABELS validation
    ENVIRONMENT "${_val_env}" TIMEOUT 300)
endforeach()

# U_mf from a stepped sweep up and down on a wider bed (4640 spheres, 0.02 x 0.01 m, frictionless
# walls; 15 holds of 0.4 s, ~30 min of a core: a fluidized hold's mean scatters by 2-4 % of the
# weight over 0.2 s, too much for the plateau's 3 %).
add_test(NAME validation.coupled.umfSweep.pack
  COMMAND ${Python3_EXECUTABLE} ${_val_py} pack ${_val_args} --work ${_val_out}/sweep
          --particles 4640 --width 0.02)
set_tests_properties(validation.coupled.umfSweep.pack PROPERTIES LABELS "validation;slow"
  ENVIRONMENT "${_val_env}" FIXTURES_SETUP coupledSweepBed TIMEOUT 600)
add_test(NAME validation.coupled.umfSweep
  COMMAND ${Python3_EXECUTABLE} ${_val_py} umfSweep ${_val_args} --work ${_val_out}/sweep --width 0.02 --hold 0.4)
set_tests_properties(validation.coupled.umfSweep PROPERTIES LABELS "validation;slow"
  ENVIRONMENT "${_val_env}" FIXTURES_REQUIRED coupledSweepBed TIMEOUT 7200)
# the same sweep with the other drag laws, each against its own U_mf (the reference's law)
foreach(law Gidaspow DiFelice)
  add_test(NAME validation.coupled.umfSweep${law}
    COMMAND ${Python3_EXECUTABLE} ${_val_py} umfSweep${law} ${_val_args} --work ${_val_out}/sweep --width 0.02 --hold 0.4)
  set_tests_properties(validation.coupled.umfSweep${law} PROPERTIES LABELS "validation;slow"
    ENVIRONMENT "${_val_env}" FIXTURES_REQUIRED coupledSweepBed TIMEOUT 7200)
endforeach()

# A bidisperse packed bed (1.14 and 2.28 mm, half the mass each; ~25 s): class counts, the
# classes' profiles against the bed's, and its composition by height, reported.
add_test(NAME validation.dem.bidispersePacking
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bidisperse_packing.py
          --pack-bed $<TARGET_FILE:ligfoam-pack-bed> --work ${_val_out}/bidisperse)
set_tests_properties(validation.dem.bidispersePacking PROPERTIES LABELS validation TIMEOUT 300
  FIXTURES_SETUP bidisperseBed)
# That bed frozen, with the polydisperse Beetstra law: its fixed-bed pressure drop against the
# law's closed form on the two classes' measured profiles (2 %).
add_test(NAME validation.coupled.fixedBedPolydisperse
  COMMAND ${Python3_EXECUTABLE} ${_val_py} fixedBedPolydisperse ${_val_args} --work ${_val_out}/bidisperse)
set_tests_properties(validation.coupled.fixedBedPolydisperse PROPERTIES LABELS validation
  ENVIRONMENT "${_val_env}" FIXTURES_REQUIRED bidisperseBed TIMEOUT 300)
# and free, the up branch (6 holds of 0.2 s): holds and U_mf against the law's closed form on the
# classes' profiles, 2 % and 5 %
add_test(NAME validation.coupled.umfUpPolydisperse
  COMMAND ${Python3_EXECUTABLE} ${_val_py} umfUpPolydisperse ${_val_args} --work ${_val_out}/bidisperse)
set_tests_properties(validation.coupled.umfUpPolydisperse PROPERTIES LABELS validation
  ENVIRONMENT "${_val_env}" FIXTURES_REQUIRED bidisperseBed TIMEOUT 900)

# tfm_bubbling.py, the TFM bubbling from near its distributor, is not registered yet: every
# closure set tried so far fails it (docs/tfm.md), and no test is left failing on purpose. It
# joins this tier (or CI, if it fits) with the closure set that passes it.
