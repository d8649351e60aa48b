fabricqa_add_test(test_camera
  SOURCES scripted_gphoto_api.cpp test_gphoto_camera.cpp test_lib_gphoto_api.cpp test_stereo_rig.cpp test_folder_backend.cpp test_device_parts.cpp
  DEPS fabricqa::camera LABELS tsan)
