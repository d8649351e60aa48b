fabricqa_add_library(pipeline
  SOURCES reconstruct.cpp
  DEPS fabricqa::common fabricqa::jobs fabricqa::calib fabricqa::stereo fabricqa::surface)
