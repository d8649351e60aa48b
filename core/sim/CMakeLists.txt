fabricqa_add_library(sim
  SOURCES specimen.cpp specimen_albedo.cpp virtual_rig.cpp height_field.cpp specimen_scene.cpp
          target_scene.cpp renderer.cpp simulation.cpp surface_score.cpp
  DEPS fabricqa::common fabricqa::calib fabricqa::surface opencv_core opencv_imgproc opencv_calib3d)
