# Resources are used in place from the build tree (copied next to bin/) and installed to
# share/fabricqa; paths.cpp finds them in either place.
file(GLOB_RECURSE FABRICQA_RESOURCE_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(FILTER FABRICQA_RESOURCE_FILES EXCLUDE REGEX "CMakeLists.txt$")
foreach(file IN LISTS FABRICQA_RESOURCE_FILES)
  configure_file(${file} ${PROJECT_BINARY_DIR}/resources/${file} COPYONLY)
endforeach()
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fabricqa
        PATTERN CMakeLists.txt EXCLUDE)
