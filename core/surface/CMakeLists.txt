fabricqa_add_library(surface
  SOURCES base_plane.cpp height_map.cpp height_resampler.cpp ply_writer.cpp triangulation.cpp
  DEPS fabricqa::common fabricqa::calib opencv_core opencv_imgproc opencv_calib3d Eigen3::Eigen)
