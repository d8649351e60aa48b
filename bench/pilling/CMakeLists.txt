add_executable(fabricqa-bench-pilling bench_pilling.cpp)
fabricqa_target_defaults(fabricqa-bench-pilling)
target_link_libraries(fabricqa-bench-pilling PRIVATE fabricqa::pilling fabricqa::grade fabricqa::sim)
