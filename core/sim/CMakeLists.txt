fabricqa_add_library(sim
  SOURCES specimen.cpp specimen_albedo.cpp
  DEPS fabricqa::common fabricqa::calib fabricqa::surface opencv_core opencv_imgproc opencv_calib3d)
