# FindLIGGGHTS: Debian's LIGGGHTS 3.8 (libliggghts-dev), which ships no CMake config.
#
# Provides the imported target LIGGGHTS::LIGGGHTS (headers as SYSTEM includes, MPI linked)
# and LIGGGHTS_VERSION. Only targets in dem-side/ may link it.
find_path(LIGGGHTS_INCLUDE_DIR NAMES lammps.h
  PATHS /usr/include/liggghts PATH_SUFFIXES liggghts
  DOC "LIGGGHTS headers (Debian: libliggghts-dev)")
find_library(LIGGGHTS_LIBRARY NAMES liggghts DOC "libliggghts.so (Debian: libliggghts-dev)")

# The headers carry no LIGGGHTS version (version.h is LAMMPS's); the library soname does.
if(LIGGGHTS_LIBRARY)
  get_filename_component(_lig_real "${LIGGGHTS_LIBRARY}" REALPATH)
  string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+$" LIGGGHTS_VERSION "${_lig_real}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LIGGGHTS
  REQUIRED_VARS LIGGGHTS_LIBRARY LIGGGHTS_INCLUDE_DIR
  VERSION_VAR LIGGGHTS_VERSION
  REASON_FAILURE_MESSAGE "install Debian's liggghts libliggghts3 libliggghts-dev (scripts/setup.sh)")

if(LIGGGHTS_FOUND AND NOT TARGET LIGGGHTS::LIGGGHTS)
  add_library(LIGGGHTS::LIGGGHTS SHARED IMPORTED)
  set_target_properties(LIGGGHTS::LIGGGHTS PROPERTIES
    IMPORTED_LOCATION "${LIGGGHTS_LIBRARY}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}"
    INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()
mark_as_advanced(LIGGGHTS_INCLUDE_DIR LIGGGHTS_LIBRARY)
