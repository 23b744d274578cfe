if(LIGFOAM_WITH_LIGGGHTS)
  add_executable(ligfoam-bench-dem DemStepBench.cpp)
  target_link_libraries(ligfoam-bench-dem PRIVATE ligfoam::dem ligfoam::dem_output CLI11::CLI11 fmt::fmt
                        ligfoam::warnings)
endif()
