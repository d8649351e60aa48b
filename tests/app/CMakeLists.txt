# The command line as other tools see it (CONTRACTS.md): the built fabricqa-cli run as a child
# process, its exit codes, its one JSON summary and the files it leaves.
if(TARGET fabricqa-cli)
  fabricqa_add_test(test_cli SOURCES test_cli_contract.cpp cli_runner.cpp
    DEPS fabricqa::common fabricqa::store opencv_imgcodecs opencv_imgproc TIMEOUT 120)
  target_compile_definitions(test_cli PRIVATE FABRICQA_CLI_PATH="$<TARGET_FILE:fabricqa-cli>")
  add_dependencies(test_cli fabricqa-cli)
endif()
