fabricqa_add_library(wrinkle
  SOURCES wrinkle_options.cpp wrinkle_detection.cpp wrinkle_tracing.cpp wrinkle_measure.cpp
          wrinkle_result.cpp synthetic_wrinkles.cpp smoothness_model.cpp
  DEPS fabricqa::common fabricqa::surface fabricqa::jobs opencv_core opencv_imgproc opencv_ximgproc)
