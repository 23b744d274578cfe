# LIGGGHTS in-process. gtest_discover_tests runs every TEST in its own process: LIGGGHTS'
# Error::all calls exit(), and a session per process keeps tests independent.
if(LIGFOAM_WITH_LIGGGHTS)
  add_executable(ligfoam_dem_integration_tests
    DemFreeFallTest.cpp DemCollisionTest.cpp DemSessionTest.cpp)
  target_link_libraries(ligfoam_dem_integration_tests PRIVATE ligfoam::dem ligfoam_mpi_gtest_main
                        fmt::fmt ligfoam::warnings)
  target_compile_definitions(ligfoam_dem_integration_tests PRIVATE
    LIGFOAM_TEST_OUTPUT_DIR="${LIGFOAM_TEST_OUTPUT_DIR}")
  gtest_discover_tests(ligfoam_dem_integration_tests
    PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)
endif()

# Parallel HDF5 snapshots: one process per rank count, under mpirun.
add_executable(ligfoam_snapshot_tests SnapshotRoundTripTest.cpp)
target_link_libraries(ligfoam_snapshot_tests PRIVATE ligfoam::dem_output ligfoam_mpi_gtest_main
                      PkgConfig::HDF5MPI ligfoam::warnings)
target_compile_definitions(ligfoam_snapshot_tests PRIVATE LIGFOAM_TEST_OUTPUT_DIR="${LIGFOAM_TEST_OUTPUT_DIR}")
foreach(np 1 2)
  add_test(NAME snapshots.roundTrip.np${np}
    COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root ${MPIEXEC_NUMPROC_FLAG} ${np}
            $<TARGET_FILE:ligfoam_snapshot_tests>)
  set_tests_properties(snapshots.roundTrip.np${np} PROPERTIES LABELS integration PROCESSORS ${np})
endforeach()
