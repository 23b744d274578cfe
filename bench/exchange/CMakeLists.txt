# Micro benchmarks of the coupling core's particle <-> cell exchange (google benchmark).
add_executable(ligfoam-bench-exchange ExchangeBench.cpp)
target_link_libraries(ligfoam-bench-exchange PRIVATE ligfoam::coupling benchmark::benchmark ligfoam::warnings)
