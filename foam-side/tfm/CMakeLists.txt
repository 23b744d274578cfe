# foam-side/tfm: the TFM reruns' solver (v1912's twoPhaseEulerFoam built from its sources, at the
# end) and what it, or Debian's binary, loads at run time with `libs`. Nothing here depends on
# coupling/ or dem-side/.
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

# One run-time library of twoPhaseEulerFoam models from one source, into build/lib:
# ligfoam_tfm_library(NAME SOURCE [EXTRA_INCLUDES dir...] [EXTRA_LIBS lib...])
function(ligfoam_tfm_library name source)
  cmake_parse_arguments(ARG "" "" "EXTRA_INCLUDES;EXTRA_LIBS" ${ARGN})
  add_library(${name} SHARED ${source})
  set_source_files_properties(${source} PROPERTIES LANGUAGE CXX)
  openfoam_target(${name}
    INCLUDES ${LIGFOAM_TFM_INCLUDES} ${ARG_EXTRA_INCLUDES}
    RAW_INCLUDES ${LIGFOAM_TFM_RAW_INCLUDES}
    LIBS ${LIGFOAM_TFM_LIBS} ${ARG_EXTRA_LIBS})
  target_link_libraries(${name} PRIVATE ligfoam::warnings)
  set_target_properties(${name} PROPERTIES OUTPUT_NAME ${name} LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endfunction()

ligfoam_tfm_library(ligfoamTfmBeetstraDrag BeetstraDrag/BeetstraMonodisperseDrag.C)
target_include_directories(ligfoamTfmBeetstraDrag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/BeetstraDrag)

# v1912's JohnsonJacksonParticleSlip with its uninitialised refValue set to zero (TypeName
# ligfoamJohnsonJacksonParticleSlip); needs twoPhaseEulerFoam's kinetic-theory library.
ligfoam_tfm_library(ligfoamTfmJohnsonJackson
  JohnsonJacksonParticleSlipFixed/JohnsonJacksonParticleSlipFixedFvPatchVectorField.C
  EXTRA_INCLUDES ${_tpef}/phaseCompressibleTurbulenceModels
  EXTRA_LIBS phaseCompressibleTurbulenceModels)

# Li & Benyahia's (2012) wall: JJ's slip and Theta conditions with the specularity of each face
# from its slip (TypeNames ligfoamLiBenyahiaParticleSlip, ligfoamLiBenyahiaParticleTheta); the
# specularity itself is analysis/LiBenyahia.hpp, header-only, unit-tested in the core.
ligfoam_tfm_library(ligfoamTfmLiBenyahia
  LiBenyahiaWall/LiBenyahiaParticleSlipFvPatchVectorField.C
  EXTRA_INCLUDES ${_tpef}/phaseCompressibleTurbulenceModels
  EXTRA_LIBS phaseCompressibleTurbulenceModels)
target_sources(ligfoamTfmLiBenyahia PRIVATE LiBenyahiaWall/LiBenyahiaParticleThetaFvPatchScalarField.C)
set_source_files_properties(LiBenyahiaWall/LiBenyahiaParticleThetaFvPatchScalarField.C PROPERTIES LANGUAGE CXX)
target_include_directories(ligfoamTfmLiBenyahia PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/LiBenyahiaWall
  ${PROJECT_SOURCE_DIR}/analysis/include)

# An fvOption that takes v1912's mean-slip production J2 out of the kinetic theory's Theta
# equation (TypeName ligfoamNoThetaSlipProduction; MFIX's Syamlal-O'Brien model has none).
ligfoam_tfm_library(ligfoamTfmThetaSources noThetaSlipProduction/noThetaSlipProduction.C)

# v1912's twoPhaseEulerFoam from its own sources (the same loop, and PIMPLE's solveEnergy switch:
# see solver/ligfoamTwoPhaseEulerFoam.C), so the TFM reruns need not solve the two energy
# equations of an isothermal bed.
add_executable(ligfoamTwoPhaseEulerFoam solver/ligfoamTwoPhaseEulerFoam.C solver/isothermalPhases.C)
set_source_files_properties(solver/ligfoamTwoPhaseEulerFoam.C solver/isothermalPhases.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTwoPhaseEulerFoam
  INCLUDES ${LIGFOAM_TFM_INCLUDES} src/sampling src/transportModels/incompressible
    ${_tpef}/phaseCompressibleTurbulenceModels
  RAW_INCLUDES ${LIGFOAM_TFM_RAW_INCLUDES} ${_tpef}
  LIBS ${LIGFOAM_TFM_LIBS} fvOptions sampling turbulenceModels compressibleTurbulenceModels
    phaseCompressibleTurbulenceModels incompressibleTransportModels)
target_include_directories(ligfoamTwoPhaseEulerFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/solver)
target_link_libraries(ligfoamTwoPhaseEulerFoam PRIVATE ligfoam::warnings)
