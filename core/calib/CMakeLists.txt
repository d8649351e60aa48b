fabricqa_add_library(calib
  SOURCES stereo_calibration.cpp targets.cpp circle_targets.cpp charuco_target.cpp synthetic_target.cpp
          mono_calibration.cpp stereo_calibrator.cpp rectification.cpp target_pdf.cpp
          view_guidance.cpp calibration_store.cpp calibration_check.cpp
  DEPS fabricqa::common fabricqa::jobs opencv_core opencv_calib3d opencv_imgproc opencv_imgcodecs opencv_features2d
       opencv_aruco)
