# FindOpenFOAM: Debian's OpenFOAM v1912 (packages openfoam, libopenfoam: binaries and libraries,
# no headers, no wmake) plus the headers of Debian's source package of the same version, which
# scripts/setup.sh unpacks into a cache.
#
# Provides
#   OpenFOAM::OpenFOAM       interface target: core headers (SYSTEM), Debian's build flags,
#                            libOpenFOAM, the --no-as-needed link that run-time selection needs
#   openfoam_target(<target> [INCLUDES <dir>...] [RAW_INCLUDES <dir>...] [LIBS <lib>...])
#       INCLUDES: directories relative to the source tree, each given a wmake-style lnInclude
#                 farm generated in the build tree (OpenFOAM includes headers by bare name);
#       RAW_INCLUDES: directories relative to the source tree, included as they are;
#       LIBS: OpenFOAM libraries by name (finiteVolume -> /usr/lib/libfiniteVolume.so).
#   OpenFOAM_SOURCE_DIR, OpenFOAM_VERSION (api, 1912), OpenFOAM_PROJECT_DIR (WM_PROJECT_DIR at
#   run time: /usr/share/openfoam), OpenFOAM_BLOCKMESH (the blockMesh executable).
# Only foam-side/ targets may use these.

if(DEFINED ENV{LIGFOAM_CACHE})
  set(_of_cache "$ENV{LIGFOAM_CACHE}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(_of_cache "$ENV{XDG_CACHE_HOME}/ligfoam")
else()
  set(_of_cache "$ENV{HOME}/.cache/ligfoam")
endif()
set(OpenFOAM_SOURCE_DIR "${_of_cache}/OpenFOAM-v1912" CACHE PATH
    "OpenFOAM v1912 source tree (headers); scripts/setup.sh fetches it")
set(OpenFOAM_PROJECT_DIR /usr/share/openfoam CACHE PATH "WM_PROJECT_DIR for running OpenFOAM")

find_library(OpenFOAM_LIBRARY NAMES OpenFOAM PATHS /usr/lib NO_DEFAULT_PATH
             DOC "Debian's libOpenFOAM.so (package libopenfoam)")
find_program(OpenFOAM_BLOCKMESH NAMES blockMesh DOC "Debian's blockMesh (package openfoam)")
if(EXISTS "${OpenFOAM_SOURCE_DIR}/META-INFO/api-info")
  file(STRINGS "${OpenFOAM_SOURCE_DIR}/META-INFO/api-info" _of_api REGEX "^api=")
  string(REGEX REPLACE "^api=" "" OpenFOAM_VERSION "${_of_api}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenFOAM
  REQUIRED_VARS OpenFOAM_LIBRARY OpenFOAM_BLOCKMESH OpenFOAM_VERSION
  VERSION_VAR OpenFOAM_VERSION
  REASON_FAILURE_MESSAGE
    "needs Debian's openfoam + libopenfoam and the v1912 sources in OpenFOAM_SOURCE_DIR=${OpenFOAM_SOURCE_DIR} (run scripts/setup.sh)")
if(NOT OpenFOAM_FOUND)
  return()
endif()

set(_of_farm_root "${CMAKE_BINARY_DIR}/_openfoam")

# A wmake-style lnInclude farm of <rel> in the build tree, made once per build tree.
function(_openfoam_lninclude rel out_var)
  set(src "${OpenFOAM_SOURCE_DIR}/${rel}")
  set(dst "${_of_farm_root}/${rel}/lnInclude")
  if(NOT IS_DIRECTORY "${src}")
    message(FATAL_ERROR "OpenFOAM include directory '${rel}' not found in ${OpenFOAM_SOURCE_DIR}")
  endif()
  if(NOT EXISTS "${dst}")
    execute_process(COMMAND sh "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/make-lninclude.sh" "${src}" "${dst}"
                    RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "could not make the lnInclude farm of ${src} in ${dst}")
    endif()
  endif()
  set(${out_var} "${dst}" PARENT_SCOPE)
endfunction()

function(_openfoam_library name out_var)
  find_library(OpenFOAM_${name}_LIBRARY NAMES ${name} PATHS /usr/lib /usr/lib/openmpi-system
               NO_DEFAULT_PATH)
  if(NOT OpenFOAM_${name}_LIBRARY)
    message(FATAL_ERROR "OpenFOAM library lib${name}.so not found in /usr/lib (package libopenfoam)")
  endif()
  mark_as_advanced(OpenFOAM_${name}_LIBRARY)
  set(${out_var} "${OpenFOAM_${name}_LIBRARY}" PARENT_SCOPE)
endfunction()

if(NOT TARGET OpenFOAM::OpenFOAM)
  add_library(OpenFOAM::OpenFOAM INTERFACE IMPORTED)
  _openfoam_lninclude(src/OpenFOAM _of_core_inc)
  _openfoam_lninclude(src/OSspecific/POSIX _of_posix_inc)
  # The flags of Debian's build (wmake rules linux64Gcc, c++Opt): double precision, 32-bit
  # labels, templates instantiated from the headers (NoRepository).
  set_target_properties(OpenFOAM::OpenFOAM PROPERTIES
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_of_core_inc};${_of_posix_inc}"
    INTERFACE_INCLUDE_DIRECTORIES "${_of_core_inc};${_of_posix_inc}"
    INTERFACE_COMPILE_DEFINITIONS "OPENFOAM=${OpenFOAM_VERSION};WM_DP;WM_LABEL_SIZE=32;NoRepository"
    INTERFACE_COMPILE_OPTIONS "-m64;-pthread;-ftemplate-depth-100"
    # Debian's g++ links --as-needed: without these, libPstream or the libraries that only
    # register run-time selectable models are dropped.
    INTERFACE_LINK_OPTIONS "-pthread;LINKER:--add-needed;LINKER:--no-as-needed"
    INTERFACE_LINK_LIBRARIES "${OpenFOAM_LIBRARY};dl;m")
endif()

function(openfoam_target target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "INCLUDES;RAW_INCLUDES;LIBS")
  set(dirs)
  foreach(rel IN LISTS arg_INCLUDES)
    _openfoam_lninclude("${rel}" d)
    list(APPEND dirs "${d}")
  endforeach()
  foreach(rel IN LISTS arg_RAW_INCLUDES)
    list(APPEND dirs "${OpenFOAM_SOURCE_DIR}/${rel}")
  endforeach()
  set(libs)
  foreach(name IN LISTS arg_LIBS)
    _openfoam_library("${name}" l)
    list(APPEND libs "${l}")
  endforeach()
  target_include_directories(${target} SYSTEM PRIVATE ${dirs})
  target_link_libraries(${target} PRIVATE ${libs} OpenFOAM::OpenFOAM)
endfunction()
