# The 3D viewer benchmark needs the GUI (Qt 6 + VTK); run it under xvfb-run -a.
if(TARGET fabricqa_ui_viewer)
  add_executable(fabricqa-bench-viewer bench_viewer.cpp)
  fabricqa_target_defaults(fabricqa-bench-viewer)
  target_link_libraries(fabricqa-bench-viewer PRIVATE fabricqa::ui_viewer Qt6::Test)
  vtk_module_autoinit(TARGETS fabricqa-bench-viewer MODULES ${VTK_LIBRARIES})
endif()
