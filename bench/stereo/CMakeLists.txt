add_executable(fabricqa-bench-stereo main.cpp)
fabricqa_target_defaults(fabricqa-bench-stereo)
target_link_libraries(fabricqa-bench-stereo PRIVATE fabricqa::stereo opencv_calib3d)
target_compile_definitions(fabricqa-bench-stereo PRIVATE
  FABRICQA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
