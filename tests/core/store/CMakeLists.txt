fabricqa_add_test(test_store SOURCES test_results_store.cpp test_crash_safety.cpp test_store_v2.cpp DEPS fabricqa::store PkgConfig::SQLITE3)
