# Each subcommand is a cmd_<name>.cpp that registers itself; a new command is a new file.
file(GLOB FABRICQA_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(fabricqa-cli main.cpp cli_command.cpp ${FABRICQA_CLI_COMMANDS})
fabricqa_target_defaults(fabricqa-cli)
target_include_directories(fabricqa-cli PRIVATE ${PROJECT_SOURCE_DIR})
# Every core module the commands use; the list grows as modules land.
set(FABRICQA_CLI_MODULES)
foreach(module IN LISTS FABRICQA_CORE_MODULES)
  if(TARGET fabricqa_${module})
    list(APPEND FABRICQA_CLI_MODULES fabricqa::${module})
  endif()
endforeach()
target_link_libraries(fabricqa-cli PRIVATE ${FABRICQA_CLI_MODULES})
install(TARGETS fabricqa-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
