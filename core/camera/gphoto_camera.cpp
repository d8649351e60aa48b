#include "core/camera/gphoto_camera.h"

#include <algorithm>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "core/camera/camera_settings.h"
#include "core/camera/exif_time.h"
#include "core/camera/gphoto_errors.h"
#include "core/camera/trigger_gate.h"
#include "core/common/log.h"
#include "core/common/option_set.h"

namespace fabricqa {
namespace {

std::string Trim(std::string text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

// Cameras that have no serial answer with an empty text or a run of zeros.
bool UsableSerial(const std::string& serial) {
  return !serial.empty() && serial.find_first_not_of('0') != std::string::npos;
}

std::string SerialFromSummary(const std::string& summary) {
  std::istringstream lines(summary);
  std::string line;
  while (std::getline(lines, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = Trim(line.substr(0, colon));
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
    if (key == "serial number" || key == "serialnumber") return Trim(line.substr(colon + 1));
  }
  return {};
}

CameraSetting::Kind SettingKind(GphotoWidget::Type type) {
  switch (type) {
    case GphotoWidget::Type::kRadio:
    case GphotoWidget::Type::kMenu: return CameraSetting::Kind::kChoice;
    case GphotoWidget::Type::kRange: return CameraSetting::Kind::kRange;
    case GphotoWidget::Type::kToggle: return CameraSetting::Kind::kToggle;
    default: return CameraSetting::Kind::kText;
  }
}

CameraSetting ToSetting(const std::string& canonical_name, const GphotoWidget& widget) {
  CameraSetting s;
  s.name = canonical_name;
  s.key = widget.name;
  s.label = widget.label;
  s.kind = SettingKind(widget.type);
  s.value = widget.value;
  s.choices = widget.choices;
  s.min = widget.min;
  s.max = widget.max;
  s.step = widget.step;
  s.read_only = widget.read_only;
  return s;
}

bool IsRamTarget(std::string target) {
  std::transform(target.begin(), target.end(), target.begin(), [](unsigned char c) { return std::tolower(c); });
  return target.find("ram") != std::string::npos;
}

}  // namespace

void GphotoCameraOptions::Check() const {
  CheckOption(busy_max_tries >= 1 && busy_max_tries <= 20, "busy_max_tries", "in [1, 20]");
  CheckOption(busy_initial_backoff_ms >= 0 && busy_initial_backoff_ms <= 10000,
              "busy_initial_backoff_ms", "in [0, 10000]");
  CheckOption(reconnect_interval_ms >= 0 && reconnect_interval_ms <= 60000, "reconnect_interval_ms",
              "in [0, 60000]");
  CheckOption(live_view_max_bad_frames >= 1, "live_view_max_bad_frames", "at least 1");
}

void GphotoCameraOptions::Describe(OptionSet& set) {
  set.Add("busy_max_tries", &busy_max_tries, "attempts of one camera call while it answers busy", 1, 20);
  set.Add("busy_initial_backoff_ms", &busy_initial_backoff_ms,
          "wait after the first busy answer (doubled after each)", 0, 10000);
  set.Add("reconnect_interval_ms", &reconnect_interval_ms,
          "how often a disconnected camera is looked for", 0, 60000);
  set.Add("live_view_max_bad_frames", &live_view_max_bad_frames,
          "consecutive undecodable live-view frames before live view stops", 1, 1000);
}

bool GphotoPortClaims::TryClaim(const std::string& port, const void* owner) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [p, o] : claims_) {
    if (p == port) return o == owner;
  }
  claims_.emplace_back(port, owner);
  return true;
}

void GphotoPortClaims::Release(const std::string& port, const void* owner) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::erase_if(claims_, [&](const auto& c) { return c.first == port && c.second == owner; });
}

GphotoCamera::GphotoCamera(std::shared_ptr<GphotoApi> api, GphotoDetectedCamera where,
                           GphotoCameraOptions options, std::shared_ptr<GphotoPortClaims> claims,
                           std::string expected_serial)
    : api_(std::move(api)),
      options_(options),
      claims_(claims ? std::move(claims) : std::make_shared<GphotoPortClaims>()),
      expected_serial_(std::move(expected_serial)),
      worker_("camera " + where.model + " at " + where.port) {
  options_.Check();
  identity_.backend = "gphoto2";
  identity_.model = where.model;
  identity_.port = where.port;
  identity_.serial = expected_serial_;
  worker_.Start([this] { return IdleStep(); });
}

GphotoCamera::~GphotoCamera() {
  try {
    Close();
  } catch (const std::exception& e) {
    FQA_LOG_WARNING << "closing " << Describe() << ": " << e.what();
  }
  worker_.Stop();
}

CameraIdentity GphotoCamera::Identity() const {
  std::lock_guard<std::mutex> lock(identity_mutex_);
  return identity_;
}

void GphotoCamera::SetEventCallback(CameraEventCallback callback) {
  std::lock_guard<std::mutex> lock(event_mutex_);
  on_event_ = std::move(callback);
}

void GphotoCamera::Emit(CameraEventKind kind, const std::string& message) {
  CameraEventCallback callback;
  {
    std::lock_guard<std::mutex> lock(event_mutex_);
    callback = on_event_;
  }
  FQA_LOG_INFO << Describe() << ": " << CameraEventKindName(kind) << ": " << message;
  if (!callback) return;
  try {
    callback(CameraEvent{kind, Identity(), message});
  } catch (const std::exception& e) {
    FQA_LOG_ERROR << "camera event handler failed: " << e.what();
  }
}

void GphotoCamera::Open() {
  worker_.Run([this] { OpenOnWorker(); });
}

void GphotoCamera::Close() {
  if (worker_.stopping()) return;
  worker_.Run([this] { CloseOnWorker(); });
}

void GphotoCamera::OpenOnWorker() {
  if (session_) return;
  const CameraIdentity where = Identity();
  if (!claims_->TryClaim(where.port, this)) {
    ThrowDevice("cannot open " + where.Describe() + ": another camera object of this program " +
                "already holds that port");
  }
  std::unique_ptr<GphotoSession> session;
  const int r = WithBusyRetry("opening", [&] { return api_->OpenCamera(where.model, where.port, &session); });
  if (r < gp_result::kOk) {
    claims_->Release(where.port, this);
    std::string message = DescribeGphotoFailure(r, api_->ResultText(r), "opening", where.Describe());
    if (ClassifyGphotoResult(r) == GphotoFailure::kGone) {
      message = "cannot open " + where.Describe() + ": nothing answers on that port (unplugged, " +
                "switched off or asleep?); connect it and detect the cameras again [libgphoto2 " +
                "error " + std::to_string(r) + " (" + api_->ResultText(r) + ")]";
    }
    if (r == gp_result::kModelNotFound) message += "; libgphoto2 has no driver named '" + where.model + "'";
    if (r == gp_result::kCameraBusy) message += " (" + std::to_string(options_.busy_max_tries) + " tries)";
    ThrowDevice(message);
  }
  const std::string serial = ReadSerial(*session);
  if (!expected_serial_.empty() && serial != expected_serial_) {
    api_->ExitCamera(*session);
    claims_->Release(where.port, this);
    ThrowDevice("the camera at " + where.port + " is serial '" + serial + "', not the expected '" +
                expected_serial_ + "'; the cameras were re-plugged: detect them again");
  }
  {
    std::lock_guard<std::mutex> lock(identity_mutex_);
    identity_.serial = serial;
  }
  if (serial.empty()) {
    FQA_LOG_WARNING << where.Describe() << " reports no serial number; it is known by its port only";
  }
  claimed_port_ = where.port;
  AdoptSession(std::move(session), where.port);
  want_open_ = true;
}

void GphotoCamera::AdoptSession(std::unique_ptr<GphotoSession> session, const std::string& port) {
  GphotoAbilities abilities;
  if (api_->GetAbilities(*session, &abilities) < gp_result::kOk) abilities = GphotoAbilities{};
  can_capture_ = abilities.can_capture_image;
  can_preview_.store(abilities.can_capture_preview);
  GphotoWidget target;
  capture_target_.clear();
  if (api_->GetSingleConfig(*session, "capturetarget", &target) >= gp_result::kOk) {
    capture_target_ = target.value;
  }
  session_ = std::move(session);
  {
    std::lock_guard<std::mutex> lock(identity_mutex_);
    identity_.port = port;
  }
  bad_frames_ = 0;
  state_.store(ConnectionState::kConnected);
}

void GphotoCamera::CloseOnWorker() {
  want_open_ = false;
  live_view_on_.store(false);
  on_frame_ = nullptr;
  if (session_) {
    const int r = api_->ExitCamera(*session_);
    if (r < gp_result::kOk) FQA_LOG_DEBUG << Describe() << ": gp_camera_exit: " << api_->ResultText(r);
    session_.reset();
  }
  if (!claimed_port_.empty()) claims_->Release(claimed_port_, this);
  claimed_port_.clear();
  state_.store(ConnectionState::kClosed);
}

std::string GphotoCamera::ReadSerial(GphotoSession& session) {
  for (const char* key : {"serialnumber", "eosserialnumber"}) {
    GphotoWidget widget;
    if (api_->GetSingleConfig(session, key, &widget) >= gp_result::kOk) {
      const std::string serial = Trim(widget.value);
      if (UsableSerial(serial)) return serial;
    }
  }
  std::string summary;
  if (api_->GetSummary(session, &summary) >= gp_result::kOk) {
    const std::string serial = SerialFromSummary(summary);
    if (UsableSerial(serial)) return serial;
  }
  return {};
}

template <typename Call>
int GphotoCamera::WithBusyRetry(const std::string& action, Call call) {
  auto backoff = std::chrono::milliseconds(options_.busy_initial_backoff_ms);
  for (int attempt = 1;; ++attempt) {
    const int r = call();
    if (r != gp_result::kCameraBusy || attempt >= options_.busy_max_tries) return r;
    Emit(CameraEventKind::kBusy, "busy during " + action + "; retry " + std::to_string(attempt) +
                                     " of " + std::to_string(options_.busy_max_tries - 1) + " in " +
                                     std::to_string(backoff.count()) + " ms");
    if (!worker_.SleepOnWorker(backoff)) return r;
    backoff *= 2;
  }
}

void GphotoCamera::Check(int result, const std::string& action) {
  if (result >= gp_result::kOk) return;
  const std::string camera = Describe();
  std::string message = DescribeGphotoFailure(result, api_->ResultText(result), action, camera);
  switch (ClassifyGphotoResult(result)) {
    case GphotoFailure::kGone:
      HandleGone(action);
      break;
    case GphotoFailure::kBusy:
      message += " (" + std::to_string(options_.busy_max_tries) + " tries)";
      break;
    case GphotoFailure::kUnsupported:
      if (action == "capture" && !can_capture_) {
        message += "; the driver for '" + Identity().model + "' offers no remote capture at all, so " +
                   "it cannot be used as a rig camera";
      }
      break;
    default:
      break;
  }
  ThrowDevice(message);
}

void GphotoCamera::HandleGone(const std::string& action) {
  if (session_) {
    api_->ExitCamera(*session_);  // may fail: the device is gone
    session_.reset();
  }
  if (!claimed_port_.empty()) claims_->Release(claimed_port_, this);
  claimed_port_.clear();
  if (state_.exchange(ConnectionState::kDisconnected) != ConnectionState::kDisconnected) {
    Emit(CameraEventKind::kDisconnected,
         "disconnected during " + action + "; waiting for it to come back (it is reopened by " +
             "its serial number, on whatever USB port)");
  }
}

bool GphotoCamera::TryReconnect() {
  std::vector<GphotoDetectedCamera> detected;
  if (api_->Autodetect(&detected) < gp_result::kOk) return false;
  const CameraIdentity me = Identity();
  for (const auto& candidate : detected) {
    if (candidate.model != me.model) continue;
    // Claim before probing: the port may belong to a sibling camera, or a sibling that is also
    // reconnecting may be probing it right now.
    if (!claims_->TryClaim(candidate.port, this)) continue;
    std::unique_ptr<GphotoSession> session;
    if (api_->OpenCamera(candidate.model, candidate.port, &session) < gp_result::kOk) {
      claims_->Release(candidate.port, this);
      continue;
    }
    const std::string serial = ReadSerial(*session);
    const bool mine = me.serial.empty() ? candidate.port == me.port : serial == me.serial;
    if (!mine) {
      api_->ExitCamera(*session);
      claims_->Release(candidate.port, this);
      continue;
    }
    claimed_port_ = candidate.port;
    AdoptSession(std::move(session), candidate.port);
    Emit(CameraEventKind::kReconnected, "reopened on " + candidate.port);
    return true;
  }
  return false;
}

std::optional<std::chrono::milliseconds> GphotoCamera::IdleStep() {
  if (!want_open_) return std::nullopt;
  if (state_.load() == ConnectionState::kDisconnected) {
    if (TryReconnect()) return std::chrono::milliseconds(0);
    return std::chrono::milliseconds(options_.reconnect_interval_ms);
  }
  if (live_view_on_.load() && session_) {
    std::optional<std::chrono::milliseconds> next = std::chrono::milliseconds(0);
    LiveViewStep(&next);
    return next;
  }
  return std::nullopt;
}

void GphotoCamera::LiveViewStep(std::optional<std::chrono::milliseconds>* next) {
  GphotoFile frame;
  const int r = api_->CapturePreview(*session_, &frame);
  const auto stop = [&](const std::string& why) {
    live_view_on_.store(false);
    on_frame_ = nullptr;
    *next = std::nullopt;
    Emit(CameraEventKind::kLiveViewStopped, why);
  };
  switch (ClassifyGphotoResult(r)) {
    case GphotoFailure::kNone:
      break;
    case GphotoFailure::kBusy:
      // Live view keeps trying while busy, at the first backoff step: a busy answer mid-stream
      // (autofocus, card write) passes on its own.
      Emit(CameraEventKind::kBusy, "busy during live view");
      *next = std::chrono::milliseconds(std::max(1, options_.busy_initial_backoff_ms));
      return;
    case GphotoFailure::kGone:
      HandleGone("live view");  // live view stays wanted and resumes after reconnection
      *next = std::chrono::milliseconds(0);
      return;
    default:
      stop(DescribeGphotoFailure(r, api_->ResultText(r), "live view", Describe()));
      return;
  }
  const std::vector<uchar> bytes(frame.bytes.begin(), frame.bytes.end());
  cv::Mat image;
  try {
    if (!bytes.empty()) image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) {
    if (++bad_frames_ >= options_.live_view_max_bad_frames) {
      stop("live view frames of " + Describe() + " cannot be decoded (" +
           std::to_string(bad_frames_) + " in a row, type '" + frame.mime_type + "')");
    }
    return;
  }
  bad_frames_ = 0;
  LiveFrame live{image, std::chrono::steady_clock::now(), ++frame_sequence_};
  if (on_frame_) {
    try {
      on_frame_(live);
    } catch (const std::exception& e) {
      FQA_LOG_ERROR << "live view consumer failed: " << e.what();
    }
  }
}

void GphotoCamera::RequireConnected(const std::string& action) {
  if (state_.load() == ConnectionState::kDisconnected) {
    ThrowDevice("cannot " + action + " with " + Describe() + ": it is disconnected; reconnect " +
                "the cable or switch it on, it is reopened automatically");
  }
  if (!session_) ThrowDevice("cannot " + action + " with " + Describe() + ": it is not open");
}

LiveFrame GphotoCamera::CaptureLiveFrame() {
  return worker_.Run([this] {
    RequireConnected("grab a live-view frame");
    if (!can_preview_.load()) {
      ThrowDevice(Describe() + " has no live view (its driver cannot capture previews); " +
                  "full-resolution captures still work");
    }
    GphotoFile frame;
    const int r = WithBusyRetry("live view", [&] { return api_->CapturePreview(*session_, &frame); });
    Check(r, "live view");
    const std::vector<uchar> bytes(frame.bytes.begin(), frame.bytes.end());
    cv::Mat image;
    if (!bytes.empty()) image = cv::imdecode(bytes, cv::IMREAD_COLOR);
    if (image.empty()) {
      ThrowDevice("the live-view frame of " + Describe() + " cannot be decoded (type '" +
                  frame.mime_type + "')");
    }
    return LiveFrame{image, std::chrono::steady_clock::now(), ++frame_sequence_};
  });
}

void GphotoCamera::StartLiveView(LiveFrameCallback on_frame) {
  worker_.Run([&] {
    RequireConnected("start live view");
    if (!can_preview_.load()) {
      ThrowDevice(Describe() + " has no live view (its driver cannot capture previews); focus " +
                  "through the viewfinder, full-resolution captures still work");
    }
    on_frame_ = std::move(on_frame);
    bad_frames_ = 0;
    live_view_on_.store(true);
  });
}

void GphotoCamera::StopLiveView() {
  if (worker_.stopping()) return;
  worker_.Run([this] {
    live_view_on_.store(false);
    on_frame_ = nullptr;
  });
}

CapturedImage GphotoCamera::Capture(TriggerGateParty* trigger) {
  return worker_.Run([&] { return CaptureOnWorker(trigger); });
}

CapturedImage GphotoCamera::CaptureOnWorker(TriggerGateParty* trigger) {
  RequireConnected("capture");
  if (trigger) trigger->ArriveAndWait();
  CapturedImage image;
  std::string folder, name;
  // The trigger time is that of the attempt the camera accepted: a busy answer means no exposure.
  const int r = WithBusyRetry("capture", [&] {
    image.trigger_time = std::chrono::steady_clock::now();
    image.wall_time = std::chrono::system_clock::now();
    return api_->Capture(*session_, &folder, &name);
  });
  Check(r, "capture");
  GphotoFile file;
  Check(WithBusyRetry("download", [&] { return api_->FileGet(*session_, folder, name, &file); }),
        "downloading " + folder + "/" + name);
  if (IsRamTarget(capture_target_)) {
    const int d = api_->FileDelete(*session_, folder, name);
    if (d < gp_result::kOk) {
      FQA_LOG_WARNING << Describe() << ": could not free " << folder << "/" << name
                      << " from the camera's RAM: " << api_->ResultText(d);
    }
  }
  image.bytes = std::move(file.bytes);
  image.original_name = name;
  image.exif_time = ReadExifCaptureTime(image.bytes);
  return image;
}

std::vector<CameraSetting> GphotoCamera::ListSettings() {
  return worker_.Run([this] {
    RequireConnected("read the settings");
    std::vector<GphotoWidget> widgets;
    Check(WithBusyRetry("reading the settings", [&] { return api_->GetConfig(*session_, &widgets); }),
          "reading the settings");
    std::vector<CameraSetting> settings;
    for (const auto& canonical : CanonicalSettings()) {
      for (const auto& key : canonical.driver_keys) {
        const auto it = std::find_if(widgets.begin(), widgets.end(),
                                     [&](const GphotoWidget& w) { return w.name == key; });
        if (it == widgets.end()) continue;
        settings.push_back(ToSetting(canonical.name, *it));
        break;
      }
    }
    return settings;
  });
}

void GphotoCamera::SetSetting(const std::string& name, const std::string& value) {
  worker_.Run([&] {
    RequireConnected("change '" + name + "'");
    const CanonicalSetting* canonical = FindCanonicalSetting(name);
    const std::vector<std::string> keys =
        canonical ? canonical->driver_keys : std::vector<std::string>{name};
    GphotoWidget widget;
    bool found = false;
    for (const auto& key : keys) {
      const int r = WithBusyRetry("reading '" + key + "'",
                                  [&] { return api_->GetSingleConfig(*session_, key, &widget); });
      if (r >= gp_result::kOk) {
        found = true;
        break;
      }
      if (ClassifyGphotoResult(r) != GphotoFailure::kOther) Check(r, "reading '" + key + "'");
    }
    if (!found) {
      std::string looked;
      for (const auto& key : keys) looked += (looked.empty() ? "" : ", ") + key;
      ThrowUsage(Describe() + " has no setting '" + name + "' (looked for: " + looked + ")");
    }
    CameraSetting setting = ToSetting(canonical ? canonical->name : name, widget);
    CheckSettingValue(setting, value, Describe());
    Check(WithBusyRetry("setting '" + setting.name + "'",
                        [&] { return api_->SetSingleConfig(*session_, widget.name, value); }),
          "setting '" + setting.name + "' to '" + value + "'");
    if (widget.name == "capturetarget") capture_target_ = value;
  });
}

}  // namespace fabricqa
