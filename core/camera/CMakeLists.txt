fabricqa_add_library(camera
  SOURCES camera_device.cpp camera_settings.cpp camera_worker.cpp exif_time.cpp gphoto_backend.cpp
          gphoto_camera.cpp gphoto_errors.cpp lib_gphoto_api.cpp trigger_gate.cpp
  DEPS fabricqa::common fabricqa::jobs PkgConfig::GPHOTO2 opencv_core opencv_imgproc
       opencv_imgcodecs)
