fabricqa_add_library(calib
  SOURCES stereo_calibration.cpp
  DEPS fabricqa::common opencv_core opencv_calib3d opencv_imgproc)
