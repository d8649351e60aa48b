fabricqa_add_test(test_report SOURCES test_reports.cpp test_repeatability.cpp DEPS fabricqa::report opencv_imgcodecs)
