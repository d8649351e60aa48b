fabricqa_add_test(test_grade SOURCES test_grade.cpp DEPS fabricqa::grade)
