# The 3D surface viewer (issue 8): VTK inside Qt 6 through our own QOpenGLWidget adapter.
fabricqa_add_library(ui_viewer
  SOURCES overlay_geometry.cpp profile_chart.cpp surface_mesh.cpp surface_probe.cpp
          specimen_folder.cpp surface_scene.cpp surface_scene_camera.cpp surface_scene_export.cpp
          surface_viewer.cpp surface_viewer_link.cpp
          surface_viewer_toolbar.cpp
          vtk_opengl_widget.cpp
  DEPS fabricqa::surface fabricqa::common Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts
       VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
       VTK::RenderingUI VTK::InteractionStyle
  PRIVATE_DEPS VTK::CommonColor VTK::RenderingAnnotation VTK::RenderingFreeType VTK::IOPLY
       VTK::IOGeometry VTK::IOImage opencv_imgproc opencv_imgcodecs)
set_target_properties(fabricqa_ui_viewer PROPERTIES AUTOMOC ON)
# VTK's object factories (OpenGL2 render classes, FreeType text, interactor styles) register
# from static initializers in the translation units that include the module headers.
vtk_module_autoinit(TARGETS fabricqa_ui_viewer MODULES ${VTK_LIBRARIES})
