fabricqa_add_library(pipeline
  SOURCES background_writes.cpp capture_and_grade.cpp grade_job.cpp grade_specimen.cpp pair_orientation.cpp reconstruct.cpp report_images.cpp simulated_rig.cpp
  DEPS fabricqa::common fabricqa::jobs fabricqa::calib fabricqa::camera fabricqa::sim fabricqa::stereo
       fabricqa::surface fabricqa::wrinkle fabricqa::pilling fabricqa::grade fabricqa::store fabricqa::report)
