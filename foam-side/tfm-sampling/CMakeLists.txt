# foam-side/tfm-sampling: the ligfoamFieldSnapshots function object (loaded with `libs`), which
# samples alpha.particles and U.particles of a TFM run on the bed grid into HDF5
# (coupling/FieldSnapshotSchema.hpp). Header-only use of coupling/ (the schema's names).
add_library(ligfoamTfmSampling SHARED fieldSnapshots/fieldSnapshots.C)
set_source_files_properties(fieldSnapshots/fieldSnapshots.C PROPERTIES LANGUAGE CXX)
openfoam_target(ligfoamTfmSampling
  INCLUDES src/finiteVolume src/meshTools
  LIBS finiteVolume meshTools)
target_include_directories(ligfoamTfmSampling PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/fieldSnapshots ${PROJECT_SOURCE_DIR}/coupling/include)
target_link_libraries(ligfoamTfmSampling PRIVATE PkgConfig::HDF5MPI nlohmann_json::nlohmann_json
                      ligfoam::warnings)
set_target_properties(ligfoamTfmSampling PROPERTIES
  OUTPUT_NAME ligfoamTfmSampling LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
