fabricqa_add_test(test_calib SOURCES test_stereo_calibration.cpp DEPS fabricqa::calib)
