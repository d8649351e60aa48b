fabricqa_add_test(test_grade SOURCES test_grade.cpp DEPS fabricqa::grade)
fabricqa_add_test(test_model_registry SOURCES test_model_registry.cpp DEPS fabricqa::grade)
