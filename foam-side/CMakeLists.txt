# foam-side/: everything that includes OpenFOAM, written in OpenFOAM's dialect. Each target
# declares the OpenFOAM source directories it includes (lnInclude farms made in the build tree)
# and the Debian OpenFOAM libraries it links.
add_executable(ligfoamMeshInfo applications/ligfoamMeshInfo/ligfoamMeshInfo.C)
set_source_files_properties(applications/ligfoamMeshInfo/ligfoamMeshInfo.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamMeshInfo
  INCLUDES src/finiteVolume src/meshTools
  LIBS finiteVolume meshTools)
target_link_libraries(ligfoamMeshInfo PRIVATE ligfoam::warnings)

# The TFM side: wall patch field and Beetstra drag for twoPhaseEulerFoam (run-time loaded).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tfm/CMakeLists.txt")
  add_subdirectory(tfm)
endif()

# The coupled CFD-DEM gas solver (OpenFOAM + the coupling core + LIGGGHTS).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/solvers/CMakeLists.txt")
  add_subdirectory(solvers)
endif()

# HDF5 field snapshots of TFM runs (the ligfoamFieldSnapshots function object).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tfm-sampling/CMakeLists.txt")
  add_subdirectory(tfm-sampling)
endif()
