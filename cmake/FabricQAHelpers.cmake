# One way to declare a library and one way to declare a test, so that warnings, sanitizers and
# include paths are the same everywhere.

set(FABRICQA_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor -Wcast-align
    -Woverloaded-virtual -Wno-missing-field-initializers
    # GCC 12 reports false -Wrestrict positives inside std::string operator+ (GCC bug 105329).
    -Wno-restrict)

function(fabricqa_target_defaults target)
  target_compile_options(${target} PRIVATE ${FABRICQA_WARNINGS})
  if(FABRICQA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(FABRICQA_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  elseif(FABRICQA_TSAN)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()

# fabricqa_add_library(NAME SOURCES a.cpp ... [DEPS target ...] [PRIVATE_DEPS target ...])
# Declares the static library fabricqa_<NAME> with alias fabricqa::<NAME>; headers are included
# from the repository root ("core/common/error.h").
function(fabricqa_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(fabricqa_${name} STATIC ${ARG_SOURCES})
  add_library(fabricqa::${name} ALIAS fabricqa_${name})
  target_include_directories(fabricqa_${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(fabricqa_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  fabricqa_target_defaults(fabricqa_${name})
endfunction()

# fabricqa_add_test(NAME SOURCES a.cpp ... [DEPS target ...] [QT] [LABELS l ...] [TIMEOUT s])
# GoogleTest tests are registered per test case; QT tests (QtTest) run as one ctest entry under
# the offscreen platform unless a display is there.
function(fabricqa_add_test name)
  cmake_parse_arguments(ARG "QT" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  fabricqa_target_defaults(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FABRICQA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FABRICQA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    FABRICQA_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(ARG_QT)
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} Qt6::Test)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "ui;${ARG_LABELS}")
  else()
    # tests/gtest_main.cpp: a temp folder per test process (ctest -j runs cases side by side).
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/gtest_main.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest)
    include(GoogleTest)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "core;${ARG_LABELS}")
  endif()
endfunction()
