fabricqa_add_test(test_sim
  SOURCES test_specimen.cpp test_virtual_rig.cpp test_renderer.cpp test_simulation.cpp
  DEPS fabricqa::sim opencv_calib3d opencv_imgproc opencv_imgcodecs)
