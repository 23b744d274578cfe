# The coupling core: no OpenFOAM, no LIGGGHTS (the layering test checks it).
add_library(ligfoam_coupling
  src/BeetstraDrag.cpp
  src/BeetstraDragBatch.cpp
  src/SphereBoxVolume.cpp
  src/CartesianGrid.cpp
  src/MeshQuery.cpp
  src/ParticleCellExchange.cpp
  src/CouplingSchedule.cpp
  src/DistributedExchange.cpp
  src/DidYouMean.cpp)
add_library(ligfoam::coupling ALIAS ligfoam_coupling)
# The vectorised drag lanes: sqrt as an instruction, selects computed on every lane, and no fused
# multiply-add, so that every target clone rounds as the scalar lane does.
set_source_files_properties(src/BeetstraDragBatch.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
target_include_directories(ligfoam_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ligfoam_coupling PUBLIC MPI::MPI_CXX PRIVATE fmt::fmt ligfoam::warnings)
