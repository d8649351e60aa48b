# Capture-to-disk latency of a simulated pair and live-preview fps through the GUI's own preview
# code (needs the GUI; run it with QT_QPA_PLATFORM=offscreen or under xvfb-run -a).
if(TARGET fabricqa_ui)
  add_executable(fabricqa-bench-capture bench_capture.cpp)
  fabricqa_target_defaults(fabricqa-bench-capture)
  target_link_libraries(fabricqa-bench-capture PRIVATE fabricqa::ui fabricqa::camera fabricqa::pipeline
                        Qt6::Widgets)
endif()
