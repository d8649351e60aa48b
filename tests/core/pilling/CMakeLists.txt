fabricqa_add_test(test_pilling SOURCES test_pilling.cpp DEPS fabricqa::pilling)
fabricqa_add_test(test_fuzzing SOURCES test_fuzzing.cpp DEPS fabricqa::pilling fabricqa::grade fabricqa::sim)
fabricqa_add_test(test_cluster_split SOURCES test_cluster_split.cpp DEPS fabricqa::pilling)
