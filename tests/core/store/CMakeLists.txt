fabricqa_add_test(test_store SOURCES test_results_store.cpp test_crash_safety.cpp DEPS fabricqa::store PkgConfig::SQLITE3)
