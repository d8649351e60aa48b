fabricqa_add_library(pilling
  SOURCES bspline_leveling.cpp surface_statistics.cpp yarn_texture.cpp pilling_options.cpp cluster_split.cpp measure_pilling.cpp pilling_json.cpp
  DEPS fabricqa::common fabricqa::jobs fabricqa::surface opencv_core opencv_imgproc Eigen3::Eigen)
