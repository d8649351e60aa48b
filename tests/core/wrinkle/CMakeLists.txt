fabricqa_add_test(test_wrinkle SOURCES test_wrinkle_measure.cpp DEPS fabricqa::wrinkle)
