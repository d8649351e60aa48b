fabricqa_add_library(camera
  SOURCES camera_device.cpp camera_settings.cpp camera_worker.cpp exif_time.cpp gphoto_backend.cpp
          folder_backend.cpp folder_pairs.cpp gphoto_camera.cpp gphoto_errors.cpp lib_gphoto_api.cpp
          rig_assignment.cpp rig_setup.cpp settings_copy.cpp simulated_camera_device.cpp stereo_rig.cpp
          trigger_gate.cpp
  DEPS fabricqa::common fabricqa::jobs PkgConfig::GPHOTO2 opencv_core opencv_imgproc
       opencv_imgcodecs)
