#include "ui/jobs/self_test_job.h"

#include <QCoreApplication>

#include <filesystem>
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/image_io.h"
#include "core/common/json.h"
#include "core/common/log.h"
#include "core/common/paths.h"

namespace fabricqa::ui {
namespace {

namespace fs = std::filesystem;

std::string Translated(const char* text) {
  return QCoreApplication::translate("SelfTest", text).toStdString();
}

void CheckResources(JobContext& context) {
  const std::string dir = ResourcesDir();
  context.Progress(0.3, dir);
  const Json manifest = Json::ReadFile((fs::path(dir) / "resources.json").string());
  if (!manifest.Contains("format")) {
    ThrowBadInput(dir + "/resources.json has no \"format\" field; reinstall FabricQA's resources");
  }
  context.Progress(1.0, dir);
  FQA_LOG_INFO << "self-test: resources folder " << dir << " is readable";
}

fs::path SelfTestFolder(const std::string& data_folder) {
  const fs::path folder = fs::path(data_folder) / "self-test";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    ThrowBadInput("cannot create " + folder.string() + ": " + ec.message() +
                  "; choose a writable data folder in Tools > Settings");
  }
  return folder;
}

void CheckDataFolder(JobContext& context, const std::string& data_folder) {
  const fs::path folder = SelfTestFolder(data_folder);
  constexpr int kFiles = 8;
  constexpr std::size_t kBytes = 512 * 1024;
  std::mt19937 random(20260101u);
  for (int i = 0; i < kFiles; ++i) {
    std::string bytes(kBytes, '\0');
    for (auto& b : bytes) b = static_cast<char>(random() & 0xff);
    const std::string path = (folder / ("block-" + std::to_string(i) + ".bin")).string();
    WriteFileAtomically(path, bytes);
    if (ReadFileBytes(path) != bytes) {
      ThrowBadInput(path + " did not read back as written; check the disk holding the data folder");
    }
    fs::remove(path);
    context.Progress(double(i + 1) / kFiles);
  }
  FQA_LOG_INFO << "self-test: wrote and verified " << kFiles << " x " << kBytes / 1024
               << " KiB in " << folder.string();
}

void CheckImageCodec(JobContext& context, const std::string& data_folder) {
  const fs::path path = SelfTestFolder(data_folder) / "codec.png";
  cv::Mat image(480, 640, CV_16UC1);
  cv::randu(image, cv::Scalar(0), cv::Scalar(65535));
  context.Progress(0.2);
  WriteImageAtomically(path.string(), image);
  context.Progress(0.6);
  const cv::Mat back = ReadImage(path.string(), cv::IMREAD_UNCHANGED);
  if (back.type() != image.type() || back.size() != image.size() ||
      cv::norm(back, image, cv::NORM_INF) != 0.0) {
    ThrowBadInput(path.string() + ": the 16-bit PNG did not round-trip exactly; the OpenCV "
                  "image codecs are broken");
  }
  fs::remove(path);
  std::error_code ec;
  fs::remove(path.parent_path(), ec);  // only if empty
  context.Progress(1.0);
  FQA_LOG_INFO << "self-test: 16-bit PNG round trip exact";
}

}  // namespace

JobSpec MakeSelfTestJob(const std::string& data_folder) {
  JobSpec spec;
  spec.name = Translated(QT_TRANSLATE_NOOP("SelfTest", "Self-test"));
  spec.priority = JobPriority::kInteractive;
  spec.stages.push_back({Translated(QT_TRANSLATE_NOOP("SelfTest", "Resources folder")), 1.0, CheckResources});
  spec.stages.push_back({Translated(QT_TRANSLATE_NOOP("SelfTest", "Data folder write/read")), 3.0,
                         [data_folder](JobContext& c) { CheckDataFolder(c, data_folder); }});
  spec.stages.push_back({Translated(QT_TRANSLATE_NOOP("SelfTest", "Image codec round trip")), 1.0,
                         [data_folder](JobContext& c) { CheckImageCodec(c, data_folder); }});
  return spec;
}

}  // namespace fabricqa::ui
