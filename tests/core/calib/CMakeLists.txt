fabricqa_add_test(test_calib SOURCES test_stereo_calibration.cpp test_targets.cpp test_mono_calibration.cpp
                  test_stereo_calibrator.cpp test_rectification.cpp DEPS fabricqa::calib)
fabricqa_add_test(test_calib_guidance SOURCES test_view_guidance.cpp DEPS fabricqa::calib)
fabricqa_add_test(test_calib_simulated_rig SOURCES test_calib_simulated_rig.cpp DEPS fabricqa::pipeline)
fabricqa_add_test(test_calibration_check SOURCES test_calibration_check.cpp DEPS fabricqa::calib)
