fabricqa_add_test(test_wrinkle SOURCES test_wrinkle_measure.cpp test_smoothness_model.cpp DEPS fabricqa::wrinkle)
