#include "core/camera/folder_backend.h"

#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/camera/exif_time.h"
#include "core/camera/trigger_gate.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/image_io.h"
#include "core/common/log.h"

namespace fabricqa {
namespace fs = std::filesystem;

CameraIdentity FolderDeviceIdentity(const std::string& folder, bool left) {
  CameraIdentity id;
  id.backend = "folder";
  id.model = std::string("image folder, ") + (left ? "left" : "right") + " images";
  id.serial = std::string("folder-") + (left ? "left" : "right");
  id.port = "folder:" + folder + (left ? "#left" : "#right");
  return id;
}

std::string DescribeRejections(const FolderScan& scan, std::size_t max_listed) {
  if (scan.rejected.empty()) return "no image was rejected";
  std::string text = std::to_string(scan.rejected.size()) + " image(s) rejected: ";
  for (std::size_t i = 0; i < scan.rejected.size() && i < max_listed; ++i) {
    text += (i ? "; " : "") + fs::path(scan.rejected[i].path).filename().string() + ": " +
            scan.rejected[i].reason;
  }
  if (scan.rejected.size() > max_listed) text += "; ...";
  return text;
}

FolderCameraDevice::FolderCameraDevice(std::shared_ptr<const FolderPairSource> source, bool left,
                                       FolderReplayOptions options)
    : source_(std::move(source)), left_(left), options_(options),
      worker_(std::string("folder replay ") + (left ? "left" : "right")) {
  if (options_.preview_max_width_px < 16 || !(options_.live_fps > 0 && options_.live_fps <= 120)) {
    ThrowUsage("folder replay: preview width must be at least 16 px and live fps in (0, 120]");
  }
  identity_ = FolderDeviceIdentity(source_->scan().folder, left);
  worker_.Start([this] { return IdleStep(); });
}

FolderCameraDevice::~FolderCameraDevice() {
  Close();
  worker_.Stop();
}

void FolderCameraDevice::Open() {
  if (source_->scan().pairs.empty()) {
    ThrowBadInput("image folder '" + source_->scan().folder + "' holds no usable stereo pair; " +
                  DescribeRejections(source_->scan()) +
                  " (pairs are named left_*/right_*, *_left/*_right, L*/R* or *_L/*_R)");
  }
  state_.store(ConnectionState::kConnected);
}

void FolderCameraDevice::Close() {
  StopLiveView();
  state_.store(ConnectionState::kClosed);
}

void FolderCameraDevice::RequireOpen(const std::string& action) const {
  if (state_.load() != ConnectionState::kConnected) {
    ThrowDevice("cannot " + action + " with " + identity_.Describe() + ": it is not open");
  }
}

std::size_t FolderCameraDevice::next_pair() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return next_pair_;
}

const std::string& FolderCameraDevice::CurrentPath() const {
  const auto& pair = source_->scan().pairs[next_pair_ % source_->scan().pairs.size()];
  return left_ ? pair.left_path : pair.right_path;
}

LiveFrame FolderCameraDevice::PreviewOfCurrentPair() {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t index = next_pair_ % source_->scan().pairs.size();
  if (index != preview_pair_ || preview_.empty()) {
    cv::Mat full = ReadImage(CurrentPath(), cv::IMREAD_COLOR);
    const double scale = std::min(1.0, static_cast<double>(options_.preview_max_width_px) / full.cols);
    if (scale < 1.0) cv::resize(full, preview_, cv::Size(), scale, scale, cv::INTER_AREA);
    else preview_ = full;
    preview_pair_ = index;
  }
  return LiveFrame{preview_.clone(), std::chrono::steady_clock::now(), ++sequence_};
}

LiveFrame FolderCameraDevice::CaptureLiveFrame() {
  RequireOpen("grab a live-view frame");
  return PreviewOfCurrentPair();
}

std::optional<std::chrono::milliseconds> FolderCameraDevice::IdleStep() {
  if (!live_view_on_.load() || !on_frame_) return std::nullopt;
  try {
    on_frame_(PreviewOfCurrentPair());
  } catch (const std::exception& e) {
    FQA_LOG_ERROR << identity_.Describe() << ": live view stopped: " << e.what();
    live_view_on_.store(false);
    on_frame_ = nullptr;
    return std::nullopt;
  }
  return std::chrono::milliseconds(static_cast<int>(1000.0 / options_.live_fps));
}

void FolderCameraDevice::StartLiveView(LiveFrameCallback on_frame) {
  RequireOpen("start live view");
  worker_.Run([&] {
    on_frame_ = std::move(on_frame);
    live_view_on_.store(true);
  });
}

void FolderCameraDevice::StopLiveView() {
  if (worker_.stopping()) return;
  worker_.Run([this] {
    live_view_on_.store(false);
    on_frame_ = nullptr;
  });
}

CapturedImage FolderCameraDevice::Capture(TriggerGateParty* trigger) {
  RequireOpen("capture");
  if (trigger) trigger->ArriveAndWait();
  CapturedImage image;
  image.trigger_time = std::chrono::steady_clock::now();
  image.wall_time = std::chrono::system_clock::now();
  std::string path;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    path = CurrentPath();
    ++next_pair_;
  }
  try {
    image.bytes = ReadFileBytes(path);
  } catch (const Error& e) {
    ThrowDevice(identity_.Describe() + ": " + e.what());
  }
  image.original_name = fs::path(path).filename().string();
  image.exif_time = ReadExifCaptureTime(image.bytes);
  return image;
}

void FolderCameraDevice::SetSetting(const std::string& name, const std::string&) {
  ThrowUsage("setting '" + name + "' cannot be changed: " + identity_.Describe() +
             " replays existing files and has no camera settings");
}

FolderBackend::FolderBackend(std::string folder, FolderReplayOptions options)
    : folder_(std::move(folder)), options_(options) {}

std::shared_ptr<const FolderPairSource> FolderBackend::Source() {
  if (!source_) source_ = std::make_shared<FolderPairSource>(ScanFolderPairs(folder_));
  return source_;
}

const FolderScan& FolderBackend::Scan() { return Source()->scan(); }

std::vector<DetectedDevice> FolderBackend::Enumerate() {
  const auto source = Source();
  if (source->scan().pairs.empty()) return {};
  std::vector<DetectedDevice> devices;
  for (const bool left : {true, false}) {
    DetectedDevice d;
    d.identity = FolderDeviceIdentity(source->scan().folder, left);
    devices.push_back(d);
  }
  return devices;
}

std::shared_ptr<CameraDevice> FolderBackend::Create(const DetectedDevice& device) {
  const std::string& port = device.identity.port;
  const bool left = port.size() >= 5 && port.compare(port.size() - 5, 5, "#left") == 0;
  return std::make_shared<FolderCameraDevice>(Source(), left, options_);
}

std::pair<std::shared_ptr<CameraDevice>, std::shared_ptr<CameraDevice>> FolderBackend::CreateRig() {
  auto left = std::make_shared<FolderCameraDevice>(Source(), true, options_);
  auto right = std::make_shared<FolderCameraDevice>(Source(), false, options_);
  left->Open();  // throws with the rejection list when the folder has no pair
  right->Open();
  return {left, right};
}

}  // namespace fabricqa
