fabricqa_add_test(test_capture_calibration SOURCES test_capture_calibration.cpp DEPS fabricqa::pipeline)
fabricqa_add_test(test_pair_orientation SOURCES test_pair_orientation.cpp DEPS fabricqa::pipeline)
fabricqa_add_test(test_grade_job SOURCES test_grade_job.cpp DEPS fabricqa::pipeline)
