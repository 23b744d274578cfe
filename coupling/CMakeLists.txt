# The coupling core: no OpenFOAM, no LIGGGHTS (the layering test checks it).
add_library(ligfoam_coupling
  src/BeetstraDrag.cpp
  src/BeetstraDragBatch.cpp
  src/DragLaw.cpp
  src/SphereBoxVolume.cpp
  src/CartesianGrid.cpp
  src/MeshQuery.cpp
  src/ParticleCellExchange.cpp
  src/VoidFraction.cpp
  src/MinimumFluidization.cpp
  src/UnitBallBatch.cpp
  src/NarrowSphereBlock.cpp
  src/CouplingSchedule.cpp
  src/DistributedExchange.cpp
  src/LocalExchange.cpp
  src/DidYouMean.cpp)
add_library(ligfoam::coupling ALIAS ligfoam_coupling)
# The vectorised kernels: the batched wedge/corner kernel (moved from analysis/), the exchange
# weights' narrow-sphere blocks and the drag lanes. sqrt as an instruction and selects
# (vectorised; errno and FP flags are never read) and no floating-point contraction, so their
# SSE2, AVX2 and AVX-512 variants (runtime dispatch, target_clones for the drag) agree bit for
# bit, with each other and with the scalar code (MeshQuery.cpp, the drag lane as compiled for
# baseline x86-64: no FMA to contract to).
set_source_files_properties(src/UnitBallBatch.cpp src/NarrowSphereBlock.cpp src/BeetstraDragBatch.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
target_include_directories(ligfoam_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ligfoam_coupling PUBLIC MPI::MPI_CXX PRIVATE fmt::fmt ligfoam::warnings)

# U_mf of a drag law at a packing, for the launcher (case files with U_mf = "computed")
add_executable(ligfoam-umf apps/ligfoam-umf.cpp)
target_link_libraries(ligfoam-umf PRIVATE ligfoam::coupling CLI11::CLI11 fmt::fmt ligfoam::warnings)
