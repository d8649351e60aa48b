# The Qt 6 Widgets shell. It is a leaf: the engine (core/) never includes Qt; this library drives
# it through the job queue and shows what the shared log writes.
set(FABRICQA_UI_SOURCES
  about/about_dialog.cpp
  about/gui_library_versions.cpp
  capture/camera_settings_panel.cpp
  capture/capture_panel.cpp
  capture/capture_session.cpp
  capture/live_preview.cpp
  capture/preview_canvas.cpp
  capture/preview_overlays.cpp
  capture/rig_box.cpp
  capture/rig_choice.cpp
  i18n/language_manager.cpp
  jobs/job_cancel_delegate.cpp
  jobs/job_event_bridge.cpp
  jobs/job_progress_delegate.cpp
  jobs/job_table_model.cpp
  jobs/jobs_dock.cpp
  jobs/self_test_job.cpp
  log/log_dock.cpp
  log/log_sink_bridge.cpp
  results/database_check.cpp
  results/export_dialog.cpp
  results/history_panel.cpp
  results/override_dialog.cpp
  results/repeatability_dialog.cpp
  results/result_panel.cpp
  results/workflow_links.cpp
  settings/general_settings.cpp
  settings/job_queue_settings.cpp
  settings/option_settings.cpp
  settings/settings_dialog.cpp
  widgets/option_form.cpp
  main_window.cpp
  welcome_panel.cpp)

fabricqa_add_library(ui
  SOURCES ${FABRICQA_UI_SOURCES}
  DEPS fabricqa::common fabricqa::jobs fabricqa::pipeline Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts
  # Only for vtkVersion in the About box; the 3D viewer brings the rendering modules later.
  PRIVATE_DEPS VTK::CommonCore opencv_imgcodecs opencv_imgproc)
add_subdirectory(viewer)
# Tools > Grade Models.
add_subdirectory(models)
target_link_libraries(fabricqa_ui PRIVATE fabricqa_ui_models)
# Tools > Calibrate the rig (the calibration wizard).
add_subdirectory(calib)
target_link_libraries(fabricqa_ui PRIVATE fabricqa_ui_calib)
# The results panel's "Open in 3D" exists only when the viewer is built.
if(TARGET fabricqa_ui_viewer)
  target_link_libraries(fabricqa_ui PRIVATE fabricqa_ui_viewer)
  target_compile_definitions(fabricqa_ui PRIVATE FABRICQA_HAVE_SURFACE_VIEWER=1)
endif()
