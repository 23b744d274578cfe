# analysis/: calibration and comparison maths, readers, mains. No OpenFOAM, no LIGGGHTS.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE _ligfoam_git OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT _ligfoam_git)
  set(_ligfoam_git "unknown")
endif()

add_library(ligfoam_analysis
  src/CalibrationOptions.cpp
  src/SlabGrid.cpp
  src/BallQuarters.cpp
  src/WallSampler.cpp
  src/WallSamplerBlock.cpp
  src/SlipRegression.cpp
  src/NoiseCorrectedSlip.cpp
  src/BlockBootstrap.cpp
  src/BatchMeans.cpp
  src/JohnsonJackson.cpp
  src/Calibration.cpp
  src/SnapshotReader.cpp
  src/CalibrateSnapshots.cpp
  src/CalibrationOutput.cpp
  src/Sha256.cpp
  # DEM/TFM comparison (figures 4-6)
  src/PlaneFields.cpp
  src/BedMetrics.cpp
  src/BubblePaths.cpp
  src/FieldSnapshotReader.cpp
  src/CompareAnalysis.cpp
  src/CompareOutput.cpp
  src/CompareSums.cpp
  src/CompareSumsJson.cpp
  src/BatchIntervals.cpp
  src/ExactSum.cpp)
add_library(ligfoam::analysis ALIAS ligfoam_analysis)
# The per-block sphere set-up of WallSampler (its wedges and corners: coupling/UnitBallBatch.hpp): sqrt as an instruction and selects
# (vectorised; errno and FP flags are never read) and no floating-point contraction, so its SSE2, AVX2 and AVX-512 variants (runtime
# dispatch) agree bit for bit.
set_source_files_properties(src/WallSamplerBlock.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
target_include_directories(ligfoam_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ligfoam_analysis
  PUBLIC ligfoam::coupling nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt PkgConfig::HDF5MPI ligfoam::warnings)

# Serial writer of the snapshot schema for tests and benchmarks.
add_library(ligfoam_analysis_testing testing/SnapshotTestWriter.cpp)
add_library(ligfoam::analysis_testing ALIAS ligfoam_analysis_testing)
target_include_directories(ligfoam_analysis_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testing)
target_link_libraries(ligfoam_analysis_testing PUBLIC ligfoam::analysis PRIVATE PkgConfig::HDF5MPI ligfoam::warnings)

add_executable(ligfoam-calibrate apps/ligfoam-calibrate.cpp)
target_compile_definitions(ligfoam-calibrate PRIVATE
  LIGFOAM_CODE_VERSION="${PROJECT_VERSION}+${_ligfoam_git}")
target_link_libraries(ligfoam-calibrate PRIVATE ligfoam::analysis CLI11::CLI11 fmt::fmt ligfoam::warnings)

# Throughput benchmark (bench/): C++ against numpy on full-bed frames, printed side by side.
add_executable(ligfoam_bench_calibration ${PROJECT_SOURCE_DIR}/bench/calibration_throughput.cpp)
target_link_libraries(ligfoam_bench_calibration PRIVATE ligfoam::analysis ligfoam::analysis_testing fmt::fmt
                      ligfoam::warnings)
target_compile_definitions(ligfoam_bench_calibration PRIVATE
  LIGFOAM_PYTHON="${Python3_EXECUTABLE}"
  LIGFOAM_NUMPY_BENCH="${PROJECT_SOURCE_DIR}/bench/calibration_binning_numpy.py")

# ligfoam-compare: DEM and TFM metrics of docs/physics.md §5, figures 4-6 (scripts/plot_compare.py).
add_executable(ligfoam-compare apps/ligfoam-compare.cpp)
target_compile_definitions(ligfoam-compare PRIVATE
  LIGFOAM_CODE_VERSION="${PROJECT_VERSION}+${_ligfoam_git}"
  LIGFOAM_PYTHON="${Python3_EXECUTABLE}"
  LIGFOAM_PLOT_COMPARE="${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_compare.py")
target_link_libraries(ligfoam-compare PRIVATE ligfoam::analysis CLI11::CLI11 fmt::fmt ligfoam::warnings)
