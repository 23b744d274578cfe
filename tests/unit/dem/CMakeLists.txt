add_executable(ligfoam_dem_unit_tests DemParametersTest.cpp)
target_link_libraries(ligfoam_dem_unit_tests PRIVATE ligfoam::dem_model fmt::fmt GTest::gtest_main ligfoam::warnings)
gtest_discover_tests(ligfoam_dem_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
