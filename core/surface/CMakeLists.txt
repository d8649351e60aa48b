fabricqa_add_library(surface
  SOURCES height_map.cpp
  DEPS fabricqa::common fabricqa::calib opencv_core opencv_imgproc opencv_calib3d)
