# Calibration maths, reader and writers of analysis/ on synthetic snapshots (no OpenFOAM, no LIGGGHTS).
add_executable(ligfoam_analysis_tests
  SyntheticBed.cpp
  CalibrationRecoveryTest.cpp
  NoisyWallBed.cpp
  NoiseBiasTest.cpp
  WallSamplerTest.cpp
  BallQuartersTest.cpp
  SnapshotReaderTest.cpp
  SlipRegressionTest.cpp
  CalibrationOutputTest.cpp
  BlockBootstrapTest.cpp
  BatchMeansTest.cpp
  Hdf5StringAttributeTest.cpp
  LiBenyahiaTest.cpp)
# WallSamplerBlock.hpp (internal to analysis/) for the test of its instruction-set variants
target_include_directories(ligfoam_analysis_tests PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)
target_link_libraries(ligfoam_analysis_tests PRIVATE ligfoam::analysis ligfoam::analysis_testing GTest::gtest_main
                      PkgConfig::HDF5MPI fmt::fmt
                      ligfoam::warnings)
target_compile_definitions(ligfoam_analysis_tests PRIVATE
  LIGFOAM_TEST_OUTPUT_DIR="${LIGFOAM_TEST_OUTPUT_DIR}"
  LIGFOAM_CALIBRATE_EXE="$<TARGET_FILE:ligfoam-calibrate>"
  LIGFOAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ligfoam_analysis_tests ligfoam-calibrate)
gtest_discover_tests(ligfoam_analysis_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
