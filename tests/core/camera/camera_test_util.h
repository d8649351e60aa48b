#pragma once
// Helpers shared by the camera tests: encoded test images, and recorders that let a test wait for
// an event or a frame count on a condition variable instead of sleeping.
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/camera/camera_device.h"

namespace fabricqa::testing {

// Long enough never to fire on a healthy run, short enough that a hang fails the test.
inline constexpr std::chrono::seconds kTestPatience{20};

inline std::string EncodedImage(const std::string& extension, int width, int height, int seed) {
  cv::Mat image(height, width, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0, 255);
  std::vector<uchar> bytes;
  cv::imencode(extension, image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

class EventRecorder {
 public:
  CameraEventCallback Callback() {
    return [this](const CameraEvent& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      events_.push_back(e);
      changed_.notify_all();
    };
  }
  // True once `count` events of `kind` were seen.
  bool WaitFor(CameraEventKind kind, int count = 1) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, kTestPatience, [&] { return CountLocked(kind) >= count; });
  }
  int Count(CameraEventKind kind) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return CountLocked(kind);
  }
  std::vector<CameraEvent> Events() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return events_;
  }

 private:
  int CountLocked(CameraEventKind kind) const {
    int n = 0;
    for (const auto& e : events_) n += e.kind == kind;
    return n;
  }
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<CameraEvent> events_;
};

class FrameCounter {
 public:
  LiveFrameCallback Callback() {
    return [this](const LiveFrame& f) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++count_;
      last_size_ = f.image_bgr.size();
      changed_.notify_all();
    };
  }
  bool WaitFor(int count) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, kTestPatience, [&] { return count_ >= count; });
  }
  int count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  cv::Size last_size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_size_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  int count_ = 0;
  cv::Size last_size_;
};

// A fresh, empty folder under the system temp dir, removed at destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("fabricqa-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path path_;
};

}  // namespace fabricqa::testing

