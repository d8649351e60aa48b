// Simulated rig timings: one full-resolution pair per scene, the cost of anti-aliasing, and the
// preview frame rate (~1000 x 660). Wall time and process CPU time are both printed: the CPU
// time does not depend on what else the machine is doing.
//
//   fabricqa-bench-sim [--quick]     (--quick: half resolution instead of full)
#include <ctime>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/common/stopwatch.h"
#include "core/sim/renderer.h"
#include "core/sim/simulation.h"
#include "core/sim/target_scene.h"

namespace {

using namespace fabricqa;
using namespace fabricqa::sim;

double CpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Timing {
  double wall_ms = 0, cpu_ms = 0;
};

template <typename F>
Timing Measure(F&& f) {
  Stopwatch w;
  const double c = CpuMs();
  f();
  return {w.ElapsedMs(), CpuMs() - c};
}

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a;
  in >> a;
  return a.empty() ? "?" : a;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const double scale = quick ? 0.5 : 1.0;
  std::printf("## Simulated rig (fabricqa-bench-sim%s)\n\n", quick ? " --quick" : "");
  std::printf("threads: %d, load average at start: %s\n\n", cv::getNumThreads(), LoadAverage().c_str());

  RigSpec rig_spec;
  rig_spec.scale = scale;
  const VirtualRig rig(rig_spec);
  Renderer* renderer = nullptr;
  const Timing setup = Measure([&] { renderer = new Renderer(rig); });
  std::printf("image size %d x %d; camera ray tables (once per rig): %.0f ms wall, %.0f ms CPU\n\n",
              rig.image_size().width, rig.image_size().height, setup.wall_ms, setup.cpu_ms);

  std::printf("| scene | scene build ms (wall / CPU) | pair render ms (wall / CPU) | CPU ns per pixel |\n");
  std::printf("|---|---|---|---|\n");
  const double pixels = 2.0 * rig.image_size().area();
  struct Case {
    const char* name;
    std::string scene;
    std::string texture;
    double severity, grade;
  };
  const Case cases[] = {
      {"plane (print, 5 deg)", "plane", "print", 0, 5},
      {"wrinkle (plain weave, severity 0.7)", "wrinkle", "plain_weave", 0.7, 5},
      {"pilling (knit, grade 2)", "pilling", "knit", 0, 2},
      {"pilling (solid dark, grade 3)", "pilling", "solid_dark", 0, 3},
  };
  for (const Case& c : cases) {
    SimulationSpec spec;
    spec.scene = c.scene;
    spec.specimen.texture = c.texture;
    spec.specimen.wrinkle_severity = c.severity;
    spec.specimen.pilling_grade = c.grade;
    if (c.scene == "plane") spec.specimen.yarn_relief = false, spec.specimen.tilt_deg = 5;
    std::shared_ptr<SpecimenScene> scene;
    const Timing build = Measure([&] { scene = BuildSpecimenScene(spec, rig); });
    RenderedPair pair;
    const Timing render = Measure([&] { pair = renderer->RenderPair(*scene, 1); });
    std::printf("| %s | %.0f / %.0f | %.0f / %.0f | %.0f |\n", c.name, build.wall_ms, build.cpu_ms, render.wall_ms,
                render.cpu_ms, render.cpu_ms * 1e6 / pixels);
  }
  for (const std::string target : {"chessboard", "twoplane-circles"}) {
    const SimTargetSpec t = SimTargetSpec::DefaultFor(target);
    const TargetScene scene(t, RandomTargetPoses(rig, t, 1, 1)[0]);
    const Timing render = Measure([&] { renderer->RenderPair(scene, 1); });
    std::printf("| calib %s (4 x 4 exact samples) | - | %.0f / %.0f | %.0f |\n", target.c_str(), render.wall_ms,
                render.cpu_ms, render.cpu_ms * 1e6 / pixels);
  }

  // Anti-aliasing cost: the same wrinkle scene at 1 x 1 (footprint prefilter only), 2 x 2, 3 x 3.
  std::printf("\nAnti-aliasing cost (wrinkle scene, left camera, %d x %d):\n\n", rig.image_size().width,
              rig.image_size().height);
  std::printf("| supersampling | render ms (wall / CPU) |\n|---|---|\n");
  SimulationSpec wrinkle;
  wrinkle.specimen.wrinkle_severity = 0.7;
  const auto wrinkle_scene = BuildSpecimenScene(wrinkle, rig);
  for (int n : {1, 2, 3}) {
    RenderOptions o;
    o.supersampling = n;
    const Renderer r(rig, o);
    const Timing t = Measure([&] { r.RenderRadiance(*wrinkle_scene, 0); });
    std::printf("| %d x %d | %.0f / %.0f |\n", n, n, t.wall_ms, t.cpu_ms);
  }

  // Preview: ~1000 x 660 per camera, both cameras.
  RigSpec preview_spec;
  preview_spec.scale = 0.25;
  const VirtualRig preview_rig(preview_spec);
  const Renderer preview(preview_rig);
  SimulationSpec pilling;
  pilling.scene = "pilling";
  pilling.specimen.pilling_grade = 3;
  const auto preview_scene = BuildSpecimenScene(pilling, preview_rig);
  const int frames = 6;
  const Timing full = Measure([&] {
    for (int i = 0; i < frames; ++i) preview.RenderPair(*preview_scene, i);
  });
  cv::Mat radiance[2] = {preview.RenderRadiance(*preview_scene, 0), preview.RenderRadiance(*preview_scene, 1)};
  const int sensor_frames = 60;
  const Timing cached = Measure([&] {
    for (int i = 0; i < sensor_frames; ++i)
      for (int c = 0; c < 2; ++c) preview.ApplySensor(radiance[c], c, i);
  });
  std::printf("\nPreview %d x %d, both cameras (pilling, grade 3):\n\n", preview_rig.image_size().width,
              preview_rig.image_size().height);
  std::printf("| mode | pair ms (wall / CPU) | fps per camera (both streaming, wall) |\n|---|---|---|\n");
  std::printf("| full re-render per frame | %.0f / %.0f | %.1f |\n", full.wall_ms / frames, full.cpu_ms / frames,
              1000.0 * frames / full.wall_ms);
  std::printf("| static scene: radiance once, sensor noise per frame | %.1f / %.1f | %.0f |\n",
              cached.wall_ms / sensor_frames, cached.cpu_ms / sensor_frames, 1000.0 * sensor_frames / cached.wall_ms);
  std::printf("\nload average at end: %s\n", LoadAverage().c_str());
  delete renderer;
  return 0;
}
