add_executable(fabricqa-bench-pipeline bench_pipeline.cpp)
fabricqa_target_defaults(fabricqa-bench-pipeline)
target_link_libraries(fabricqa-bench-pipeline PRIVATE fabricqa::pipeline opencv_calib3d opencv_imgcodecs opencv_imgproc)

add_executable(fabricqa-bench-plate bench_plate.cpp)
fabricqa_target_defaults(fabricqa-bench-plate)
target_link_libraries(fabricqa-bench-plate PRIVATE fabricqa::pipeline opencv_calib3d opencv_imgproc)
