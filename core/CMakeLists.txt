# Engine modules, plain C++20 (no Qt), listed in FABRICQA_CORE_MODULES (top-level CMakeLists).
# A module joins the build when its folder exists, so capabilities land one at a time.
foreach(module IN LISTS FABRICQA_CORE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
