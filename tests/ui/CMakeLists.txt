# QtTest suites for the GUI shell; each runs offscreen unless QT_QPA_PLATFORM says otherwise.
fabricqa_add_test(test_ui_jobs SOURCES test_job_adapter.cpp ui_test_main.h DEPS fabricqa::ui QT)
fabricqa_add_test(test_ui_log SOURCES test_log_dock.cpp ui_test_main.h DEPS fabricqa::ui QT)
fabricqa_add_test(test_ui_option_form SOURCES test_option_form.cpp ui_test_main.h DEPS fabricqa::ui QT)
fabricqa_add_test(test_ui_main_window SOURCES test_main_window.cpp ui_test_main.h DEPS fabricqa::ui QT)
fabricqa_add_test(test_ui_capture SOURCES test_capture.cpp ui_test_main.h DEPS fabricqa::ui fabricqa::ui_viewer QT TIMEOUT 1500)
# "Open in 3D" renders through GLX (VTK has no EGL/OSMesa here): run on the X server ctest runs
# under (xvfb-run), not offscreen, or that test would only ever be skipped.
set_tests_properties(test_ui_capture PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
fabricqa_add_test(test_ui_models SOURCES test_models.cpp ui_test_main.h DEPS fabricqa::ui fabricqa::ui_models fabricqa::pipeline QT)
add_subdirectory(viewer)
fabricqa_add_test(test_ui_workflow SOURCES test_workflow.cpp ui_test_main.h DEPS fabricqa::ui PkgConfig::SQLITE3 QT TIMEOUT 900)
fabricqa_add_test(test_ui_camera_preview
  SOURCES test_camera_preview.cpp ${PROJECT_SOURCE_DIR}/tests/core/camera/scripted_gphoto_api.cpp ui_test_main.h
  DEPS fabricqa::ui fabricqa::camera QT)
fabricqa_add_test(test_ui_calib_wizard SOURCES test_calib_wizard.cpp ui_test_main.h DEPS fabricqa::ui fabricqa::ui_calib QT TIMEOUT 600)
fabricqa_add_test(test_ui_capture_calibration SOURCES test_capture_calibration.cpp ui_test_main.h DEPS fabricqa::ui QT TIMEOUT 600)
fabricqa_add_test(test_ui_capture_rig
  SOURCES test_capture_rig.cpp ${PROJECT_SOURCE_DIR}/tests/core/camera/scripted_gphoto_api.cpp ui_test_main.h
  DEPS fabricqa::ui fabricqa::camera QT TIMEOUT 120)
fabricqa_add_test(test_ui_workflow_startup SOURCES test_startup_database.cpp ui_test_main.h DEPS fabricqa::ui QT TIMEOUT 120)
