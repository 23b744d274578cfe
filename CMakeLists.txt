# ligfoam: CFD-DEM (LIGGGHTS + OpenFOAM) co-simulation, wall-BC calibration and TFM reruns.
cmake_minimum_required(VERSION 3.25)
project(ligfoam VERSION 0.1.0 LANGUAGES C CXX)

# ---- options ----------------------------------------------------------------------------------
option(LIGFOAM_WITH_OPENFOAM "Build foam-side/ (needs Debian's OpenFOAM v1912 and its sources)" ON)
option(LIGFOAM_WITH_LIGGGHTS "Build dem-side/ (needs Debian's LIGGGHTS 3.8 with headers)" ON)
option(LIGFOAM_BUILD_TESTS "Build the tests (ctest labels: unit, integration, regression, validation)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)   # OpenFOAM v1912 headers do not compile as C++20 (DiagonalMatrix.H)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)   # also read by the layering test
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Python for figures and test helpers: Debian's interpreter (numpy, h5py, matplotlib from apt).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian's python3")
find_package(Python3 REQUIRED COMPONENTS Interpreter)

include(LigfoamWarnings)      # ligfoam::warnings, for project targets only
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
# Parallel HDF5 (Debian's Open MPI build); the serial library can read what it writes.
pkg_check_modules(HDF5MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)                # command-line mains
find_package(Eigen3 3.3 REQUIRED NO_MODULE) # small dense linear algebra (fits)
find_package(benchmark REQUIRED)            # bench/

if(LIGFOAM_WITH_LIGGGHTS)
  find_package(LIGGGHTS 3.8 REQUIRED)
endif()
if(LIGFOAM_WITH_OPENFOAM)
  find_package(OpenFOAM 1912 REQUIRED)
endif()

if(LIGFOAM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# ---- the parts (dependencies point one way: foam-side -> coupling <- dem-side) ---------------
add_subdirectory(coupling)
add_subdirectory(numerics)   # the pressure preconditioner's multigrid
add_subdirectory(analysis)
add_subdirectory(dem-side)   # its LIGGGHTS target only if LIGFOAM_WITH_LIGGGHTS
if(LIGFOAM_WITH_OPENFOAM)
  add_subdirectory(foam-side)
endif()
if(LIGFOAM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
add_subdirectory(launcher)
