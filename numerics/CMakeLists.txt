# Numerical methods the coupled solver uses that are not coupling: the multigrid V-cycle of its
# pressure preconditioner. Plain C++, no OpenFOAM (the layering test checks it).
add_library(ligfoam_numerics src/CartesianMultigrid.cpp)
add_library(ligfoam::numerics ALIAS ligfoam_numerics)
target_include_directories(ligfoam_numerics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ligfoam_numerics PRIVATE ligfoam::warnings)
