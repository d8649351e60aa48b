fabricqa_add_library(stereo
  SOURCES bspline.cpp cost_filter.cpp evaluate.cpp grey.cpp match_options.cpp matcher.cpp ncc.cpp phase1.cpp
          narrow_fit.cpp peak_rows.cpp plane_prior.cpp refine.cpp synthetic_pair.cpp validity.cpp warp.cpp
          pixel_cost.cpp segment_planes.cpp weighted_median.cpp contrast_normalize.cpp stage_clock.cpp cross_scale.cpp vertical.cpp
  DEPS fabricqa::common fabricqa::jobs opencv_core opencv_imgproc opencv_imgcodecs opencv_ximgproc Eigen3::Eigen)
# errno is never read here and no floating-point exception is trapped: without these GCC keeps
# every loop with a sqrt, or with arithmetic inside a ?:, one pixel at a time.
target_compile_options(fabricqa_stereo PRIVATE -fno-math-errno -fno-trapping-math)
