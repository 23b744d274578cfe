# Geometry kernels of the coupling core (no OpenFOAM, no LIGGGHTS).
add_executable(ligfoam_geometry_tests SphereBoxVolumeTest.cpp)
target_link_libraries(ligfoam_geometry_tests PRIVATE ligfoam::coupling GTest::gtest_main ligfoam::warnings)
gtest_discover_tests(ligfoam_geometry_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
