# Benchmark programs: one folder each (bench/<name>/CMakeLists.txt). They print tables with our
# numbers beside the peer's, measured in the same run, and feed docs/benchmarks.md.
file(GLOB FABRICQA_BENCH_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS FABRICQA_BENCH_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
