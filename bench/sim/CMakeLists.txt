add_executable(fabricqa-bench-sim bench_sim.cpp)
fabricqa_target_defaults(fabricqa-bench-sim)
target_link_libraries(fabricqa-bench-sim PRIVATE fabricqa::sim)
