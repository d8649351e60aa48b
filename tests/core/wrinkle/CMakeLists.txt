fabricqa_add_test(test_wrinkle SOURCES test_wrinkle_measure.cpp test_smoothness_model.cpp test_wrinkle_grade.cpp DEPS fabricqa::wrinkle)
