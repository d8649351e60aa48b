#pragma once
// Replays the image pairs of a folder as a two-camera rig: the left device's n-th capture is the
// n-th pair's left file, byte for byte, and likewise on the right (after the last pair it starts
// again from the first). Live view shows the pair the next capture will return, scaled down.
// Pairing rules and rejection reasons: folder_pairs.h.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/camera/camera_device.h"
#include "core/camera/camera_worker.h"
#include "core/camera/folder_pairs.h"

namespace fabricqa {

struct FolderReplayOptions {
  int preview_max_width_px = 1000;
  double live_fps = 10.0;
};

// The scanned folder, shared by its two devices.
class FolderPairSource {
 public:
  explicit FolderPairSource(FolderScan scan) : scan_(std::move(scan)) {}
  const FolderScan& scan() const { return scan_; }

 private:
  FolderScan scan_;
};

class FolderCameraDevice : public CameraDevice {
 public:
  FolderCameraDevice(std::shared_ptr<const FolderPairSource> source, bool left,
                     FolderReplayOptions options = {});
  ~FolderCameraDevice() override;

  CameraIdentity Identity() const override { return identity_; }
  ConnectionState State() const override { return state_.load(); }
  // Throws Error(kBadInput) listing why each image was rejected if the folder has no pair.
  void Open() override;
  void Close() override;
  bool SupportsLiveView() const override { return true; }
  LiveFrame CaptureLiveFrame() override;
  void StartLiveView(LiveFrameCallback on_frame) override;
  void StopLiveView() override;
  bool LiveViewRunning() const override { return live_view_on_.load(); }
  CapturedImage Capture(TriggerGateParty* trigger = nullptr) override;
  // A folder has no camera settings: the list is empty and SetSetting throws Error(kUsage).
  std::vector<CameraSetting> ListSettings() override { return {}; }
  void SetSetting(const std::string& name, const std::string& value) override;
  void SetEventCallback(CameraEventCallback) override {}

  // Index of the pair the next Capture returns.
  std::size_t next_pair() const;

 private:
  const std::string& CurrentPath() const;
  LiveFrame PreviewOfCurrentPair();
  std::optional<std::chrono::milliseconds> IdleStep();
  void RequireOpen(const std::string& action) const;

  const std::shared_ptr<const FolderPairSource> source_;
  const bool left_;
  const FolderReplayOptions options_;
  CameraIdentity identity_;
  std::atomic<ConnectionState> state_{ConnectionState::kClosed};
  std::atomic<bool> live_view_on_{false};

  mutable std::mutex mutex_;
  std::size_t next_pair_ = 0;
  std::uint64_t sequence_ = 0;
  std::size_t preview_pair_ = static_cast<std::size_t>(-1);
  cv::Mat preview_;
  LiveFrameCallback on_frame_;  // worker only

  CameraWorker worker_;
};

class FolderBackend : public CameraBackend {
 public:
  explicit FolderBackend(std::string folder, FolderReplayOptions options = {});
  std::string Name() const override { return "folder"; }
  // The folder's left and right devices, or nothing if it holds no valid pair.
  std::vector<DetectedDevice> Enumerate() override;
  std::shared_ptr<CameraDevice> Create(const DetectedDevice& device) override;
  // The scan behind the devices (rejected images with reasons). Scans on first use.
  const FolderScan& Scan();
  // Both devices, left first. Throws Error(kBadInput) listing the rejections if no pair is valid.
  std::pair<std::shared_ptr<CameraDevice>, std::shared_ptr<CameraDevice>> CreateRig();

 private:
  std::shared_ptr<const FolderPairSource> Source();

  std::string folder_;
  FolderReplayOptions options_;
  std::shared_ptr<const FolderPairSource> source_;
};

// The identity of a folder's left or right device (serial "folder-left" / "folder-right").
CameraIdentity FolderDeviceIdentity(const std::string& folder, bool left);

// "3 images rejected: a.jpg: reason; ..." for messages.
std::string DescribeRejections(const FolderScan& scan, std::size_t max_listed = 10);

}  // namespace fabricqa
