execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE FABRICQA_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT FABRICQA_GIT_REVISION)
  set(FABRICQA_GIT_REVISION "unknown")
endif()
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/core/common/version.h @ONLY)

# SHA-256 of the captured images (sha256.cpp). Global: the static library's users link it too.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
set_target_properties(OpenSSL::Crypto PROPERTIES IMPORTED_GLOBAL TRUE)

fabricqa_add_library(common
  SOURCES atomic_file.cpp clock.cpp image_io.cpp json.cpp library_versions.cpp log.cpp option_set.cpp
          paths.cpp pdf_document.cpp pfm.cpp process_memory.cpp sha256.cpp
  DEPS opencv_core opencv_imgcodecs Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS PkgConfig::GPHOTO2 libsvm::svm PkgConfig::SQLITE3 OpenSSL::Crypto)
