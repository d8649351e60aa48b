cmake_minimum_required(VERSION 3.25)
project(FabricQA VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "3D fabric wrinkle and pilling grading workstation")

option(FABRICQA_BUILD_TESTS "Build the test suite" ON)
option(FABRICQA_BUILD_GUI "Build the Qt 6 workstation GUI (needs Qt Widgets and VTK)" ON)
option(FABRICQA_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(FABRICQA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FABRICQA_TSAN "Build with ThreadSanitizer (exclusive with FABRICQA_SANITIZE)" OFF)
option(FABRICQA_WERROR "Treat compiler warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The build contract (CONTRACTS.md): binaries in BUILD/bin, runnable from the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FabricQAHelpers)
include(GNUInstallDirs)

find_package(Threads REQUIRED)
# No highgui: Debian builds it against Qt 5, which would clash with our Qt 6.
find_package(OpenCV 4.5 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d aruco ximgproc)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GPHOTO2 REQUIRED IMPORTED_TARGET libgphoto2)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
# libsvm ships no CMake config: find its header and library by hand.
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)
add_library(libsvm::svm UNKNOWN IMPORTED)
set_target_properties(libsvm::svm PROPERTIES IMPORTED_LOCATION ${LIBSVM_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${LIBSVM_INCLUDE_DIR})

if(FABRICQA_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts PrintSupport Test LinguistTools)
  # Debian's VTK::mpi module needs MPI's C target to exist before VTK is configured.
  find_package(MPI COMPONENTS C)
  # Explicit components only: a bare find_package(VTK) drags in VTK's Qt 5 GUI module.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersCore FiltersGeneral FiltersSources
    FiltersModeling InteractionStyle InteractionWidgets RenderingCore RenderingOpenGL2
    RenderingAnnotation RenderingFreeType RenderingLOD IOImage IOPLY IOGeometry ImagingCore)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
endif()

if(FABRICQA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# Engine modules in dependency order (core/<module>, tests/core/<module>).
set(FABRICQA_CORE_MODULES common jobs calib camera sim stereo surface wrinkle pilling grade store
    report pipeline)
add_subdirectory(core)
add_subdirectory(app)
if(FABRICQA_BUILD_GUI)
  add_subdirectory(ui)
  add_subdirectory(translations)
endif()
add_subdirectory(resources)
if(FABRICQA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FABRICQA_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
add_subdirectory(packaging)
