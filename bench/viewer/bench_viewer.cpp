// 3D viewer benchmark: load time (specimen folder to first frame) and frames per second while the
// camera turns, for a reference-size height map (2500 x 1700 samples, what a 3888 x 2592
// stereo pair gives at 0.1 mm) and half of it. Needs an X server with GLX: xvfb-run -a.
//
//   fabricqa-bench-viewer [--frames N] [--view WxH] [--map WxH] [--still-triangles N]
//                         [--moving-triangles N] [--tile-triangles N] [--no-still] [--log-stalls]
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <QApplication>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <opencv2/core.hpp>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "core/common/process_memory.h"
#include "core/surface/height_map.h"
#include "tests/ui/viewer/viewer_test_scenes.h"
#include "ui/viewer/surface_viewer.h"
#include "ui/viewer/vtk_opengl_widget.h"

using namespace fabricqa;
using namespace fabricqa::ui;

namespace {

double WallSeconds() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
// llvmpipe's rasterizer threads count here too: on the shared 2-core machine the wall time
// includes waiting for other people's processes, the CPU time does not.
double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
double ResidentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096.0 / (1024.0 * 1024.0);
}

// Renders, shows and waits for the GPU (here: llvmpipe) to finish the frame.
// grabFramebuffer paints synchronously (QWidget::repaint may be deferred to the window's
// next update on Qt 6) and reads the frame back, as the window compositor would.
void Frame(SurfaceViewer& viewer) {
  viewer.view()->scheduleRender();
  viewer.view()->grabFramebuffer();
}

struct Rates {
  double wall_fps = 0, cpu_ms_per_frame = 0;
};

Rates Rotate(SurfaceViewer& viewer, int frames) {
  vtkRenderer* renderer = viewer.scene().renderer();
  int rendered = 0;
  auto counter = QObject::connect(viewer.view(), &VtkOpenGLWidget::frameRendered, [&rendered] { ++rendered; });
  Frame(viewer);  // upload outside the measurement
  const double wall = WallSeconds(), cpu = CpuSeconds();
  for (int i = 0; i < frames; ++i) {
    renderer->GetActiveCamera()->Azimuth(360.0 / frames);
    renderer->ResetCameraClippingRange();
    Frame(viewer);
  }
  const double elapsed = WallSeconds() - wall, cpu_elapsed = CpuSeconds() - cpu;
  QObject::disconnect(counter);
  if (rendered < frames) {
    std::fprintf(stderr, "only %d of %d frames were rendered\n", rendered, frames);
  }
  return {frames / elapsed, 1000.0 * cpu_elapsed / frames};
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 90;
  QSize view_size(1024, 768);
  bool still_frames = true;
  bool log_stalls = false;  // every GUI-thread stall over 20 ms of its CPU, to stderr
  ViewerOptions options;
  std::vector<cv::Size> sizes = {cv::Size(2500, 1700), cv::Size(1250, 850)};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
      frames = std::max(10, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--view") && i + 1 < argc) {
      int w = 0, h = 0;
      if (std::sscanf(argv[++i], "%dx%d", &w, &h) == 2 && w > 0 && h > 0) view_size = QSize(w, h);
    } else if (!std::strcmp(argv[i], "--map") && i + 1 < argc) {
      int w = 0, h = 0;
      if (std::sscanf(argv[++i], "%dx%d", &w, &h) == 2 && w > 1 && h > 1) sizes = {cv::Size(w, h)};
    } else if (!std::strcmp(argv[i], "--still-triangles") && i + 1 < argc) {
      options.max_still_triangles = std::max(2LL, std::atoll(argv[++i]));
    } else if (!std::strcmp(argv[i], "--moving-triangles") && i + 1 < argc) {
      options.max_interactive_triangles = std::max(2LL, std::atoll(argv[++i]));
    } else if (!std::strcmp(argv[i], "--no-still")) {
      still_frames = false;
    } else if (!std::strcmp(argv[i], "--tile-triangles") && i + 1 < argc) {
      options.max_tile_triangles = std::max(2LL, std::atoll(argv[++i]));
    } else if (!std::strcmp(argv[i], "--log-stalls")) {
      log_stalls = true;
    } else {
      std::fprintf(stderr, "usage: fabricqa-bench-viewer [--frames N] [--view WxH] [--map WxH] [--still-triangles N] [--moving-triangles N] [--tile-triangles N] [--no-still] [--log-stalls]\n");
      return 2;
    }
  }
  // As app/gui/main.cpp: llvmpipe's per-frame bin memory then stays in the heap.
  fabricqa::RetainFreedMemory();
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "xcb");
  if (qEnvironmentVariableIsEmpty("DISPLAY")) {
    std::fprintf(stderr, "fabricqa-bench-viewer needs an X display: run it under xvfb-run -a\n");
    return 1;
  }
  QSurfaceFormat::setDefaultFormat(VtkOpenGLWidget::defaultSurfaceFormat());
  QApplication app(argc, argv);
  const char* renderer_name = nullptr;

  std::printf("## 3D viewer\n\n");
  std::printf("| height map | still mesh (stride) | moving mesh (stride) | first image s (wall / cpu) | "
              "full detail s (wall / cpu) | longest GUI stall ms (wall / GUI cpu) | memory MiB | moving fps (cpu ms/frame) | still fps (cpu ms/frame) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const cv::Size size : sizes) {
    HeightMap map = testing::FabricSurface(size.width, size.height, 0.1 * 2500 / size.width);
    // Yarn-scale texture so the surface is not smoother than a real one.
    cv::Mat noise(map.height_mm.size(), CV_32FC1);
    cv::RNG(8).fill(noise, cv::RNG::NORMAL, 0.0, 0.02);
    map.height_mm += noise;

    SurfaceViewer viewer(nullptr, options);
    viewer.resize(view_size + QSize(0, 80));
    viewer.show();
    if (!QTest::qWaitForWindowExposed(&viewer)) {
      std::fprintf(stderr, "window not exposed\n");
      return 1;
    }
    viewer.view()->setFixedSize(view_size);
    QApplication::processEvents();
    Frame(viewer);
    if (renderer_name == nullptr) {
      renderer_name = reinterpret_cast<const char*>(
          viewer.view()->context()->functions()->glGetString(GL_RENDERER));
      renderer_name = renderer_name ? strdup(renderer_name) : "unknown";
    }
    // The user's path: a specimen folder as the pipeline writes it, read and meshed on the
    // viewer's loader thread; the first image shows the moving mesh, the full one follows.
    QTemporaryDir folder;
    WriteHeightMap(folder.filePath("height.pfm").toStdString(), folder.filePath("height.json").toStdString(), map);
    const double rss_before = ResidentMiB();
    // The viewer's own path, as a user sees it: nothing here forces a frame. A 10 ms timer on
    // the GUI thread records the longest time the event loop did not get to run (the window
    // does not respond that long) from openSpecimenFolder until the full mesh is on screen.
    double first_wall = 0, first_cpu = 0, full_wall = 0, full_cpu = 0;
    bool first_shown = false, full_shown = false;
    QSignalSpy loaded(&viewer, &SurfaceViewer::specimenLoaded);
    auto frames_seen = QObject::connect(viewer.view(), &VtkOpenGLWidget::frameRendered, [&] {
      if (loaded.isEmpty()) return;
      const double now_wall = WallSeconds(), now_cpu = CpuSeconds();
      if (!first_shown) {
        first_shown = true;
        first_wall = now_wall, first_cpu = now_cpu;
      }
      if (!full_shown && !viewer.scene().interactive() && viewer.scene().pendingStillTiles() == 0) {
        full_shown = true;
        full_wall = now_wall, full_cpu = now_cpu;
      }
    });
    QTimer ticker;
    ticker.setInterval(10);
    ticker.setTimerType(Qt::PreciseTimer);
    // Under load the wall gaps include waiting for a core; the GUI thread's own CPU time
    // between two ticks does not (llvmpipe's rasterizer threads are not in it).
    double last_tick = 0, longest_gap = 0, last_tick_cpu = 0, longest_gap_cpu = 0;
    QObject::connect(&ticker, &QTimer::timeout, [&] {
      const double now = WallSeconds(), now_cpu = ThreadCpuSeconds();
      longest_gap = std::max(longest_gap, now - last_tick);
      longest_gap_cpu = std::max(longest_gap_cpu, now_cpu - last_tick_cpu);
      if (log_stalls && now_cpu - last_tick_cpu > 0.02) {
        std::fprintf(stderr, "GUI stall %.0f ms wall / %.0f ms GUI cpu: %s, %d still tiles not yet shown, %s\n",
                     1000 * (now - last_tick), 1000 * (now_cpu - last_tick_cpu),
                     loaded.isEmpty() ? "loading" : "loaded", viewer.scene().pendingStillTiles(),
                     viewer.scene().interactive() ? "moving" : "at rest");
      }
      last_tick = now, last_tick_cpu = now_cpu;
    });
    const double wall = WallSeconds(), cpu = CpuSeconds();
    last_tick = wall, last_tick_cpu = ThreadCpuSeconds();
    ticker.start();
    viewer.openSpecimenFolder(folder.path());
    while (!full_shown && WallSeconds() - wall < 60.0) {
      QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    }
    ticker.stop();
    QObject::disconnect(frames_seen);
    longest_gap = std::max(longest_gap, WallSeconds() - last_tick);
    longest_gap_cpu = std::max(longest_gap_cpu, ThreadCpuSeconds() - last_tick_cpu);
    if (!full_shown) {
      std::fprintf(stderr, "the full-detail mesh did not reach the screen within 60 s\n");
      return 1;
    }
    first_wall -= wall, first_cpu -= cpu, full_wall -= wall, full_cpu -= cpu;
    const double memory = ResidentMiB() - rss_before;

    viewer.beginInteraction();
    const Rates moving = Rotate(viewer, frames);
    viewer.scene().setInteractive(false);
    const Rates still = still_frames ? Rotate(viewer, std::max(10, frames / 6)) : Rates{};
    std::printf("| %d x %d | %lld tri (%d) in %d tiles | %lld tri (%d) | %.2f / %.2f | %.2f / %.2f | %.0f / %.0f | %.0f | %.1f (%.1f) | %.1f (%.1f) |\n",
                size.width, size.height, static_cast<long long>(viewer.scene().stillTriangles()),
                viewer.scene().stillStride(), viewer.scene().stillTileCount(), static_cast<long long>(viewer.scene().interactiveTriangles()),
                viewer.scene().interactiveStride(), first_wall, first_cpu, full_wall, full_cpu, 1000.0 * longest_gap, 1000.0 * longest_gap_cpu, memory,
                moving.wall_fps, moving.cpu_ms_per_frame, still.wall_fps, still.cpu_ms_per_frame);
    std::fflush(stdout);
  }
  std::printf("\nView %d x %d px, %d frames of %.1f deg azimuth steps, each rendered, shown and "
              "read back; renderer: %s. First image = from openSpecimenFolder (height.pfm + height.json "
              "read and both meshes built on the loader thread) to the first frame on screen (moving mesh); "
              "full detail = until the still mesh is on screen too, through the viewer's own event-loop path (no "
              "frame forced). Longest GUI stall = the largest gap between the ticks of a 10 ms timer on the GUI "
              "thread over that time, and the most CPU time the GUI thread itself spent between two ticks. CPU = the process's CPU time, "
              "llvmpipe's and the loader's threads included. Memory = resident-set growth while loading.\n",
              view_size.width(), view_size.height(), frames, 360.0 / frames, renderer_name);
  return 0;
}
