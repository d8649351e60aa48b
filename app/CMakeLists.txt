add_subdirectory(cli)
if(FABRICQA_BUILD_GUI)
  add_subdirectory(gui)
endif()
