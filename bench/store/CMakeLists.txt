add_executable(fabricqa-bench-store bench_store.cpp)
fabricqa_target_defaults(fabricqa-bench-store)
target_link_libraries(fabricqa-bench-store PRIVATE fabricqa::store)
