fabricqa_add_test(test_report SOURCES test_reports.cpp DEPS fabricqa::report opencv_imgcodecs)
