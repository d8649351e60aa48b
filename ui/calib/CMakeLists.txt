# The calibration wizard (issue 4): its own library, linked into the GUI shell by ui/.
fabricqa_add_library(ui_calib
  SOURCES calib_wizard.cpp calib_target_page.cpp calib_capture_page.cpp calib_review_page.cpp
  DEPS fabricqa::calib fabricqa::camera fabricqa::jobs fabricqa::pipeline Qt6::Widgets Qt6::Charts
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs)
set_target_properties(fabricqa_ui_calib PROPERTIES AUTOMOC ON)
