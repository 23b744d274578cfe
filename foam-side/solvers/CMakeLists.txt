# foam-side/solvers: the coupled CFD-DEM gas solver. The one target where foam-side (OpenFOAM),
# the coupling core and dem-side (LIGGGHTS, snapshots) meet.
if(NOT LIGFOAM_WITH_LIGGGHTS)
  message(STATUS "ligfoamCoupledFoam: skipped (needs LIGFOAM_WITH_LIGGGHTS)")
  return()
endif()

set(_src ligfoamCoupledFoam)
add_executable(ligfoamCoupledFoam
  ${_src}/ligfoamCoupledFoam.C
  ${_src}/cartesianMeshQuery.C
  ${_src}/cartesianMGPreconditioner.C
  ${_src}/couplingPropertiesReader.C
  ${_src}/coupledCaseChecks.C
  ${_src}/coupledCheckpoint.C
  ${_src}/particleCoupling.C
  ${_src}/particleSnapshots.C
  ${_src}/staticMeshReconstruct.C)
set_source_files_properties(
  ${_src}/ligfoamCoupledFoam.C ${_src}/cartesianMeshQuery.C ${_src}/cartesianMGPreconditioner.C
  ${_src}/couplingPropertiesReader.C ${_src}/coupledCaseChecks.C ${_src}/coupledCheckpoint.C
  ${_src}/particleCoupling.C ${_src}/particleSnapshots.C ${_src}/staticMeshReconstruct.C
  PROPERTIES LANGUAGE CXX)
target_include_directories(ligfoamCoupledFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${_src})
openfoam_target(ligfoamCoupledFoam
  INCLUDES src/finiteVolume src/meshTools
  LIBS finiteVolume meshTools)
target_link_libraries(ligfoamCoupledFoam PRIVATE
  ligfoam::coupling ligfoam::numerics ligfoam::dem ligfoam::dem_output MPI::MPI_CXX fmt::fmt nlohmann_json::nlohmann_json ligfoam::warnings)
