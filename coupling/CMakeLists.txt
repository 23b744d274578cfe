# The coupling core: no OpenFOAM, no LIGGGHTS (the layering test checks it).
add_library(ligfoam_coupling
  src/BeetstraDrag.cpp
  src/SphereBoxVolume.cpp
  src/CartesianGrid.cpp
  src/MeshQuery.cpp
  src/ParticleCellExchange.cpp
  src/CouplingSchedule.cpp
  src/DistributedExchange.cpp
  src/DidYouMean.cpp)
add_library(ligfoam::coupling ALIAS ligfoam_coupling)
target_include_directories(ligfoam_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ligfoam_coupling PUBLIC MPI::MPI_CXX PRIVATE fmt::fmt ligfoam::warnings)
