# foam-side/solvers: the coupled CFD-DEM gas solver. The one target where foam-side (OpenFOAM),
# the coupling core and dem-side (LIGGGHTS, snapshots) meet.
if(NOT LIGFOAM_WITH_LIGGGHTS)
  message(STATUS "ligfoamCoupledFoam: skipped (needs LIGFOAM_WITH_LIGGGHTS)")
  return()
endif()

set(_src ligfoamCoupledFoam)
# U from the fluxes, compiled once for the solver and its test (tests/integration/solver)
add_library(ligfoamStaticMeshReconstruct OBJECT ${_src}/staticMeshReconstruct.C)
set_source_files_properties(${_src}/staticMeshReconstruct.C PROPERTIES LANGUAGE CXX)
target_include_directories(ligfoamStaticMeshReconstruct INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/${_src})
openfoam_target(ligfoamStaticMeshReconstruct INCLUDES src/finiteVolume src/meshTools LIBS finiteVolume meshTools)
target_link_libraries(ligfoamStaticMeshReconstruct PRIVATE ligfoam::warnings)

add_executable(ligfoamCoupledFoam
  ${_src}/ligfoamCoupledFoam.C
  ${_src}/cartesianMeshQuery.C
  ${_src}/cartesianMGPreconditioner.C
  ${_src}/couplingPropertiesReader.C
  ${_src}/coupledCaseChecks.C
  ${_src}/coupledCheckpoint.C
  ${_src}/particleCoupling.C
  ${_src}/particleCouplingOpen.C
  ${_src}/particleForcesDump.C
  ${_src}/particleSnapshots.C)
set_source_files_properties(
  ${_src}/ligfoamCoupledFoam.C ${_src}/cartesianMeshQuery.C ${_src}/cartesianMGPreconditioner.C
  ${_src}/couplingPropertiesReader.C ${_src}/coupledCaseChecks.C ${_src}/coupledCheckpoint.C
  ${_src}/particleCoupling.C ${_src}/particleCouplingOpen.C ${_src}/particleForcesDump.C
  ${_src}/particleSnapshots.C
  PROPERTIES LANGUAGE CXX)
target_include_directories(ligfoamCoupledFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${_src})
openfoam_target(ligfoamCoupledFoam
  INCLUDES src/finiteVolume src/meshTools
  LIBS finiteVolume meshTools)
target_link_libraries(ligfoamCoupledFoam PRIVATE ligfoamStaticMeshReconstruct
  ligfoam::coupling ligfoam::numerics ligfoam::dem ligfoam::dem_output MPI::MPI_CXX fmt::fmt nlohmann_json::nlohmann_json ligfoam::warnings)
