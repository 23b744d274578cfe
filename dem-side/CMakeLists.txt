# The LIGGGHTS adapter: the only targets that see LIGGGHTS headers.
add_library(ligfoam_dem
  src/DemSession.cpp)
add_library(ligfoam::dem ALIAS ligfoam_dem)
target_include_directories(ligfoam_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ligfoam_dem
  PUBLIC ligfoam::coupling MPI::MPI_CXX
  PRIVATE LIGGGHTS::LIGGGHTS ligfoam::warnings)
