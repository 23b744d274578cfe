# Warnings for ligfoam's own targets. Third-party headers (OpenFOAM, LIGGGHTS) are SYSTEM
# includes, so these flags never report on code we do not own.
add_library(ligfoam_warnings INTERFACE)
add_library(ligfoam::warnings ALIAS ligfoam_warnings)
target_compile_options(ligfoam_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
  -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2)
