#include "core/common/library_versions.h"

#include <gphoto2/gphoto2-version.h>
#include <libsvm/svm.h>
#include <sqlite3.h>

#include <Eigen/Core>
#include <opencv2/core/utility.hpp>
#include <opencv2/core/version.hpp>

#include "core/common/version.h"

namespace fabricqa {

std::vector<std::pair<std::string, std::string>> CoreLibraryVersions() {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("FabricQA", std::string(kVersion) + " (" + kGitRevision + ")");
  out.emplace_back("OpenCV", cv::getVersionString());
  out.emplace_back("Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                                "." + std::to_string(EIGEN_MINOR_VERSION));
  const char** gp = gp_library_version(GP_VERSION_SHORT);
  out.emplace_back("libgphoto2", gp && gp[0] ? gp[0] : "unknown");
  out.emplace_back("libsvm", std::to_string(libsvm_version / 100) + "." + std::to_string(libsvm_version % 100));
  out.emplace_back("SQLite", sqlite3_libversion());
  return out;
}

}  // namespace fabricqa
