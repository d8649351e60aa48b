# The 3D viewer's tests need an X server with GLX (xvfb-run -a; CI wraps ctest in it).
fabricqa_add_test(test_viewer QT TIMEOUT 600
  SOURCES test_viewer.cpp viewer_test_scenes.h
  DEPS fabricqa::ui_viewer VTK::ImagingCore VTK::IOImage VTK::IOPLY VTK::IOGeometry)
set_target_properties(test_viewer PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS test_viewer MODULES ${VTK_LIBRARIES})
