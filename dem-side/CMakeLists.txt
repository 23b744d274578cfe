# dem-side/: the DEM bed. Two targets so the parameter maths and script generation are
# unit-tested without LIGGGHTS; only ligfoam_dem sees LIGGGHTS headers.
add_library(ligfoam_dem_model
  src/DemParameters.cpp
  src/BedScript.cpp
  src/DemParameterTable.cpp)
add_library(ligfoam::dem_model ALIAS ligfoam_dem_model)
target_include_directories(ligfoam_dem_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ligfoam_dem_model PUBLIC ligfoam::coupling PRIVATE fmt::fmt ligfoam::warnings)

if(LIGFOAM_WITH_LIGGGHTS)
  add_library(ligfoam_dem
    src/DemSession.cpp)
  add_library(ligfoam::dem ALIAS ligfoam_dem)
  target_link_libraries(ligfoam_dem
    PUBLIC ligfoam::dem_model MPI::MPI_CXX
    PRIVATE LIGGGHTS::LIGGGHTS fmt::fmt ligfoam::warnings)
endif()

# Particle snapshots (parallel HDF5 + XDMF). No LIGGGHTS: it writes coupling::ParticleBatch.
add_library(ligfoam_dem_output src/SnapshotWriter.cpp)
add_library(ligfoam::dem_output ALIAS ligfoam_dem_output)
target_include_directories(ligfoam_dem_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ligfoam_dem_output
  PUBLIC ligfoam::coupling MPI::MPI_CXX
  PRIVATE PkgConfig::HDF5MPI fmt::fmt ligfoam::warnings)

target_sources(ligfoam_dem_model PRIVATE src/BedPacking.cpp)
target_link_libraries(ligfoam_dem_model PUBLIC MPI::MPI_CXX)

if(LIGFOAM_WITH_LIGGGHTS)
  add_executable(ligfoam-pack-bed apps/ligfoam-pack-bed.cpp)
  target_link_libraries(ligfoam-pack-bed PRIVATE ligfoam::dem CLI11::CLI11 fmt::fmt
                        nlohmann_json::nlohmann_json ligfoam::warnings)
endif()

add_executable(ligfoam-dem-check apps/ligfoam-dem-check.cpp)
target_link_libraries(ligfoam-dem-check PRIVATE ligfoam::dem_model ligfoam::dem_output fmt::fmt
                      nlohmann_json::nlohmann_json ligfoam::warnings)
