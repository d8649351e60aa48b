fabricqa_add_test(test_sim SOURCES test_specimen.cpp DEPS fabricqa::sim)
