add_executable(fabricqa-bench-calib main.cpp)
fabricqa_target_defaults(fabricqa-bench-calib)
target_link_libraries(fabricqa-bench-calib PRIVATE fabricqa::calib opencv_calib3d opencv_imgcodecs)
target_compile_definitions(fabricqa-bench-calib PRIVATE
  FABRICQA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
