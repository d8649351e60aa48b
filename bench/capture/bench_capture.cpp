// Simulated rig, as the operator meets it:
//  1. capture-to-files-on-disk latency of one pair: from the trigger (StereoRig::CapturePair) to
//     both image files and the JSON sidecar renamed into place, at full and half resolution, for
//     the first capture of a new specimen (its radiance is rendered) and for repeat captures of the
//     same specimen (radiance cached: sensor noise + PNG encode + atomic write);
//  2. live-preview fps per camera with both streaming, through the GUI's own code: CaptureSession's
//     rig, LivePreview / CameraPreview (frame conversion, histogram, sharpness, optional peaking
//     and loupe on the camera threads, queued hand-over, painting) in an offscreen QApplication.
//  3. with --grade N: Capture & Grade of N specimens through the GUI's own path (CaptureSession:
//     the capture job, then the grade job it submits, both on the queue's workers, the outcome
//     delivered to the GUI thread by the job snapshots): from start() to gradeFinished(), at full
//     resolution, the specimen's radiance rendered beforehand (a real camera delivers its files).
// Wall and process CPU time are printed with the load average: the machine is shared.
//
//   QT_QPA_PLATFORM=offscreen fabricqa-bench-capture [--quick] [--preview-seconds N] [--grade N]
//   (--quick: half resolution only, one repeat)
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "core/camera/stereo_rig.h"
#include "core/common/atomic_file.h"
#include "core/common/json.h"
#include "core/common/process_memory.h"
#include "core/common/stopwatch.h"
#include "core/jobs/job_queue.h"
#include "core/pipeline/simulated_rig.h"
#include "ui/capture/capture_session.h"
#include "ui/capture/live_preview.h"
#include "ui/jobs/job_event_bridge.h"

namespace {

using namespace fabricqa;
namespace fs = std::filesystem;

double CpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a.empty() ? "?" : a + " " + b + " " + c;
}

struct Timing {
  double wall_ms = 0, cpu_ms = 0;
};

void CaptureLatency(double scale, int repeats, const std::string& dir) {
  SimulatedRigOptions options;
  options.rig.scale = scale;
  SimulatedRig sim(options);
  StereoRig rig(sim.left_device(), sim.right_device(), (fs::path(dir) / "rig.json").string());
  sim::SpecimenSpec spec;
  spec.texture = "knit";
  spec.pilling_grade = 3;
  spec.wrinkle_severity = 0.3;
  sim.Place(spec);
  const std::string session = (fs::path(dir) / ("scale_" + std::to_string(scale))).string();
  fs::create_directories(session);
  const auto capture = [&] {
    Stopwatch w;
    const double c = CpuMs();
    const PairCaptureResult r = rig.CapturePair({session, "", "bench"});
    Timing t{w.ElapsedMs(), CpuMs() - c};
    if (!r.complete) std::fprintf(stderr, "incomplete pair: %s\n", r.message.c_str());
    return std::make_pair(t, r);
  };
  const auto [first, pair] = capture();
  const std::size_t bytes = pair.left.bytes + pair.right.bytes;
  std::printf("| %.2f (%d x %d) | first (radiance rendered) | %.0f | %.0f | %.1f | %.1f |\n", scale,
              static_cast<int>(3888 * scale), static_cast<int>(2592 * scale), first.wall_ms, first.cpu_ms,
              pair.skew_ms, bytes / 1e6);
  Timing sum;
  for (int i = 0; i < repeats; ++i) {
    const auto [t, r] = capture();
    sum.wall_ms += t.wall_ms;
    sum.cpu_ms += t.cpu_ms;
    std::printf("| %.2f | repeat %d (radiance cached) | %.0f | %.0f | %.1f | %.1f |\n", scale, i + 1, t.wall_ms,
                t.cpu_ms, r.skew_ms, (r.left.bytes + r.right.bytes) / 1e6);
  }
  if (repeats > 1) {
    std::printf("| %.2f | repeat mean of %d | %.0f | %.0f | | |\n", scale, repeats, sum.wall_ms / repeats,
                sum.cpu_ms / repeats);
  }
  std::fflush(stdout);
}

// A capture session whose database, sessions, rig pairing and calibrations all live in `dir`.
ui::CaptureSessionOptions SessionOptionsIn(const std::string& dir) {
  ui::CaptureSessionOptions options;
  options.db_path = (fs::path(dir) / "results.sqlite").string();
  options.sessions_dir = (fs::path(dir) / "sessions").string();
  options.rig_assignment_path = (fs::path(dir) / "rig.json").string();
  options.calibrations_dir = (fs::path(dir) / "calibrations").string();
  return options;
}

void PreviewFps(const std::string& dir, double seconds, bool aids) {
  JobQueue queue;
  ui::JobEventBridge events(queue);
  ui::CaptureSession session(queue, events, SessionOptionsIn(dir));
  ui::LivePreview preview(session);
  preview.resize(1400, 700);
  preview.show();
  if (aids) {
    for (int i = 0; i < 2; ++i) {
      ui::PreviewOverlayOptions o;
      o.peaking = true;
      o.loupe = true;
      o.loupe_zoom = 2;
      o.grid = ui::PreviewGrid::kThirds;
      preview.camera(i)->setOverlayOptions(o);
    }
  }
  preview.start();
  // Warm-up: the first frame renders the preview radiance of the placed specimen.
  QElapsedTimer timer;
  timer.start();
  while ((preview.camera(0)->framesShown() < 3 || preview.camera(1)->framesShown() < 3) && timer.elapsed() < 120000) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  const std::uint64_t shown0[2] = {preview.camera(0)->framesShown(), preview.camera(1)->framesShown()};
  const std::uint64_t dropped0[2] = {preview.camera(0)->framesDropped(), preview.camera(1)->framesDropped()};
  const double cpu0 = CpuMs();
  timer.restart();
  // The GUI thread's worst gap between two event-loop turns: how responsive it stayed.
  qint64 worst_gap = 0, last = 0;
  while (timer.elapsed() < static_cast<qint64>(seconds * 1000)) {
    QApplication::processEvents(QEventLoop::AllEvents, 5);
    const qint64 now = timer.elapsed();
    worst_gap = std::max(worst_gap, now - last);
    last = now;
  }
  const double wall_s = timer.elapsed() / 1000.0;
  const double cpu_s = (CpuMs() - cpu0) / 1000.0;
  const QImage& img = preview.camera(0)->lastImage();
  for (int i = 0; i < 2; ++i) {
    const double fps = (preview.camera(i)->framesShown() - shown0[i]) / wall_s;
    const auto dropped = preview.camera(i)->framesDropped() - dropped0[i];
    std::printf("| %s | %s | %d x %d | %.1f | %llu | %.1f | %lld |\n", i == 0 ? "left" : "right",
                aids ? "peaking + loupe 2:1 + thirds grid" : "plain", img.width(), img.height(), fps,
                static_cast<unsigned long long>(dropped), 100.0 * cpu_s / wall_s, static_cast<long long>(worst_gap));
  }
  std::fflush(stdout);
  preview.stop();
}

// The grade job's own stage timings (result.json's timings_ms, wall ms) of specimen `code`.
std::string StageTimings(const std::string& dir, const std::string& code) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename() != "result.json" || e.path().string().find(code + "-") == std::string::npos) continue;
    const Json timings = Json::Parse(ReadFileBytes(e.path().string())).At("timings_ms");
    std::string text;
    for (const char* stage : {"read_images", "rectify", "match", "surface", "wrinkles", "pills", "grade", "files_wait"}) {
      if (const Json* v = timings.Find(stage)) text += std::string(stage) + " " + std::to_string(static_cast<int>(v->AsDouble())) + ", ";
    }
    return text.empty() ? text : text.substr(0, text.size() - 2);
  }
  return "?";
}

// Capture & Grade as the operator's click runs it, full resolution.
void GuiCaptureAndGrade(const std::string& dir, int specimens) {
  JobQueue queue;
  ui::JobEventBridge events(queue);
  ui::CaptureSessionOptions options = SessionOptionsIn(dir);
  options.simulated_scale = 1.0;
  ui::CaptureSession session(queue, events, options);
  sim::SpecimenSpec spec;
  spec.wrinkle_severity = 0.45;
  spec.pilling_grade = 3;
  session.simulatedRig()->Place(spec);
  SimulatedFrameRequest warm;
  warm.full_resolution = true;
  session.simulatedRig()->Frame(0, warm);
  session.simulatedRig()->Frame(1, warm);

  QString finished, failed;
  QObject::connect(&session, &ui::CaptureSession::gradeFinished, [&](const QString& code, const QString&) { finished = code; });
  QObject::connect(&session, &ui::CaptureSession::gradeFailed,
                   [&](const QString& code, const QString& message) { failed = code + ": " + message; });
  for (int i = 0; i < specimens; ++i) {
    SpecimenRecord specimen;
    specimen.code = "GUI-BENCH-" + std::to_string(i + 1);
    specimen.test_method = "AATCC TM124";
    finished.clear();
    failed.clear();
    QElapsedTimer timer;
    timer.start();
    const double cpu0 = CpuMs();
    session.start(specimen, std::nullopt);
    // The GUI thread sleeps in its event loop as the workstation's does (a processEvents() loop
    // would spin a core away from the jobs).
    QEventLoop loop;
    QTimer::singleShot(300000, &loop, &QEventLoop::quit);
    const auto quit_finished = QObject::connect(&session, &ui::CaptureSession::gradeFinished, &loop, &QEventLoop::quit);
    const auto quit_failed = QObject::connect(&session, &ui::CaptureSession::gradeFailed, &loop, &QEventLoop::quit);
    if (finished.isEmpty() && failed.isEmpty()) loop.exec();
    QObject::disconnect(quit_finished);
    QObject::disconnect(quit_failed);
    const qint64 wall = timer.elapsed();
    const double cpu = CpuMs() - cpu0;
    if (!failed.isEmpty()) {
      std::printf("| %d | failed: %s | | |\n", i + 1, failed.toStdString().c_str());
    } else {
      std::printf("| %d | %s | %lld | %.0f | %s |\n", i + 1, finished.toStdString().c_str(),
                  static_cast<long long>(wall), cpu, StageTimings(dir, specimen.code).c_str());
    }
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // The memory policy of fabricqa's main(), so the GUI path is timed as the workstation runs it.
  fabricqa::RetainFreedMemory();
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  bool quick = false;
  double preview_seconds = 10;
  int grade_specimens = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    if (a == "--preview-seconds" && i + 1 < argc) preview_seconds = std::stod(argv[++i]);
    if (a == "--grade" && i + 1 < argc) grade_specimens = std::stoi(argv[++i]);
  }
  QTemporaryDir user_dirs;
  qputenv("XDG_DATA_HOME", (user_dirs.path() + "/data").toUtf8());
  qputenv("XDG_CONFIG_HOME", (user_dirs.path() + "/config").toUtf8());
  QApplication app(argc, argv);
  const std::string dir = user_dirs.path().toStdString();

  std::printf("## Simulated rig capture and preview (fabricqa-bench-capture%s)\n\n", quick ? " --quick" : "");
  std::printf("threads: %d, load average at start: %s\n\n", cv::getNumThreads(), LoadAverage().c_str());
  std::printf("Capture to files on disk (trigger -> both PNGs + JSON sidecar renamed into place):\n\n");
  std::printf("| scale | capture | wall ms | CPU ms | trigger skew ms | MB written |\n|---|---|---|---|---|---|\n");
  if (!quick) CaptureLatency(1.0, 3, dir);
  CaptureLatency(0.5, quick ? 1 : 3, dir);
  std::printf("\nload average after captures: %s\n\n", LoadAverage().c_str());

  std::printf("Live preview, both cameras streaming through CaptureSession + LivePreview (%.0f s each):\n\n",
              preview_seconds);
  std::printf("| camera | aids | frame | fps | frames dropped | process CPU %% (of 1 core) | worst GUI gap ms |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  PreviewFps(dir + "/plain", preview_seconds, false);
  PreviewFps(dir + "/aids", preview_seconds, true);
  if (grade_specimens > 0) {
    std::printf("\nCapture & Grade through CaptureSession (the GUI's path), full resolution, start() to "
                "gradeFinished():\n\n| specimen | code | wall ms | process CPU ms | grade job stages, wall ms |\n|---|---|---|---|---|\n");
    GuiCaptureAndGrade(dir + "/grade", grade_specimens);
  }
  std::printf("\nload average at end: %s\n", LoadAverage().c_str());
  return 0;
}
