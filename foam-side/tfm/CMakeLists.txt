# foam-side/tfm: what twoPhaseEulerFoam (Debian's v1912 binary) loads at run time with `libs`
# for ligfoam's TFM reruns. Neither library depends on coupling/ or dem-side/.
set(_tpef applications/solvers/multiphase/twoPhaseEulerFoam)

# The calibrated wall slip for the solids velocity (partialSlip family; finiteVolume only).
add_library(ligfoamTfmWallSlip SHARED
  calibratedParticleSlip/calibratedParticleSlipFvPatchVectorField.C)
set_source_files_properties(calibratedParticleSlip/calibratedParticleSlipFvPatchVectorField.C
  PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTfmWallSlip
  INCLUDES src/finiteVolume src/meshTools
  LIBS finiteVolume meshTools)
target_include_directories(ligfoamTfmWallSlip PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/calibratedParticleSlip)
target_link_libraries(ligfoamTfmWallSlip PRIVATE ligfoam::warnings)
set_target_properties(ligfoamTfmWallSlip PROPERTIES
  OUTPUT_NAME ligfoamTfmWallSlip LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Beetstra drag for twoPhaseEulerFoam (TypeName Beetstra, class BeetstraMonodisperse).
# Only twoPhaseEulerFoam's own interfacialModels/twoPhaseSystem directories: never
# src/phaseSystemModels (reactingEulerFoam has classes of the same names).
set(LIGFOAM_TFM_INCLUDES
  src/finiteVolume src/meshTools
  src/transportModels/compressible
  src/thermophysicalModels/basic
  src/TurbulenceModels/turbulenceModels
  src/TurbulenceModels/compressible
  src/TurbulenceModels/phaseCompressible
  ${_tpef}/interfacialModels
  ${_tpef}/twoPhaseSystem
  CACHE INTERNAL "OpenFOAM include directories of twoPhaseEulerFoam models")
set(LIGFOAM_TFM_RAW_INCLUDES src/transportModels/incompressible/transportModel
  CACHE INTERNAL "OpenFOAM raw include directories of twoPhaseEulerFoam models")
set(LIGFOAM_TFM_LIBS
  finiteVolume meshTools compressibleEulerianInterfacialModels compressibleTwoPhaseSystem
  compressibleTransportModels fluidThermophysicalModels specie
  CACHE INTERNAL "OpenFOAM libraries of twoPhaseEulerFoam models")

add_library(ligfoamTfmBeetstraDrag SHARED BeetstraDrag/BeetstraMonodisperseDrag.C)
set_source_files_properties(BeetstraDrag/BeetstraMonodisperseDrag.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTfmBeetstraDrag
  INCLUDES ${LIGFOAM_TFM_INCLUDES}
  RAW_INCLUDES ${LIGFOAM_TFM_RAW_INCLUDES}
  LIBS ${LIGFOAM_TFM_LIBS})
target_include_directories(ligfoamTfmBeetstraDrag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/BeetstraDrag)
target_link_libraries(ligfoamTfmBeetstraDrag PRIVATE ligfoam::warnings)
set_target_properties(ligfoamTfmBeetstraDrag PROPERTIES
  OUTPUT_NAME ligfoamTfmBeetstraDrag LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# v1912's JohnsonJacksonParticleSlip with its uninitialised refValue set to zero (TypeName
# ligfoamJohnsonJacksonParticleSlip); needs twoPhaseEulerFoam's kinetic-theory library.
add_library(ligfoamTfmJohnsonJackson SHARED
  JohnsonJacksonParticleSlipFixed/JohnsonJacksonParticleSlipFixedFvPatchVectorField.C)
set_source_files_properties(
  JohnsonJacksonParticleSlipFixed/JohnsonJacksonParticleSlipFixedFvPatchVectorField.C
  PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTfmJohnsonJackson
  INCLUDES ${LIGFOAM_TFM_INCLUDES} ${_tpef}/phaseCompressibleTurbulenceModels
  RAW_INCLUDES ${LIGFOAM_TFM_RAW_INCLUDES}
  LIBS ${LIGFOAM_TFM_LIBS} phaseCompressibleTurbulenceModels)
target_link_libraries(ligfoamTfmJohnsonJackson PRIVATE ligfoam::warnings)
set_target_properties(ligfoamTfmJohnsonJackson PROPERTIES
  OUTPUT_NAME ligfoamTfmJohnsonJackson LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# An fvOption that takes v1912's mean-slip production J2 out of the kinetic theory's Theta
# equation (TypeName ligfoamNoThetaSlipProduction; MFIX's Syamlal-O'Brien model has none).
add_library(ligfoamTfmThetaSources SHARED noThetaSlipProduction/noThetaSlipProduction.C)
set_source_files_properties(noThetaSlipProduction/noThetaSlipProduction.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTfmThetaSources
  INCLUDES ${LIGFOAM_TFM_INCLUDES}
  RAW_INCLUDES ${LIGFOAM_TFM_RAW_INCLUDES}
  LIBS ${LIGFOAM_TFM_LIBS})
target_link_libraries(ligfoamTfmThetaSources PRIVATE ligfoam::warnings)
set_target_properties(ligfoamTfmThetaSources PROPERTIES
  OUTPUT_NAME ligfoamTfmThetaSources LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
