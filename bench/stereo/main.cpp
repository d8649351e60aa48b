// fabricqa-bench-stereo: our matcher (proposed method and the baselines of the accuracy ladder)
// beside OpenCV StereoSGBM, measured in the same run. Prints Markdown tables for
// docs/benchmarks.md.
//
//   fabricqa-bench-stereo [--data DIR] [--large-scale S] [--skip-large] [--skip-middlebury]
//                         [--skip-baselines-large] [--reps N] [--phase2-max-pixels N]
//                         [--refits-per-level N] [--iterations N] [--retain-heap] [--pair NAME]
//                         [--set NAME=VALUE]...
//
// --pair NAME: only the Middlebury pairs whose name contains NAME (e.g. tsukuba), and of the
// matchers only ours proposed (with the option's rows) and SGBM: for quick looks at one pair.
//
// --set NAME=VALUE: a matcher option (MatchOptions, as `fabricqa-cli match` spells them) for
// every row of ours, e.g. --set cost_filter_scales=0 to see the cost filter without its coarser
// scales.
//
// --retain-heap: glibc keeps freed memory in the heap (no mmap per large block, no trim), so a
// buffer freed by one stage is reused by the next without first-touch page faults, which cost
// ~100 ms of CPU per 40 MB on this VM. fabricqa and fabricqa-cli do this in main()
// (core/common/process_memory.h); the flag lets the benchmark show both.

#include <sys/resource.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/option_set.h"
#include "core/common/process_memory.h"
#include "core/common/stopwatch.h"
#include "core/stereo/evaluate.h"
#include "core/stereo/matcher.h"
#include "core/stereo/synthetic_pair.h"


using namespace fabricqa;
using namespace fabricqa::stereo;

namespace {

// OpenCV's SGBM with the "dense" settings of the data READMEs: colour input, 5 x 5 blocks,
// P1 = 8*3*25, P2 = 32*3*25, no uniqueness / speckle / left-right filtering, the invalid left
// border filled with the first valid value of each row.
cv::Mat SgbmDense(const cv::Mat& left, const cv::Mat& right, int min_d, int num_d, double* ms) {
  const int cn = left.channels();
  auto sgbm = cv::StereoSGBM::create(min_d, num_d, 5, 8 * cn * 25, 32 * cn * 25, -1, 63, 0, 0, 0,
                                     cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat raw;
  Stopwatch watch;
  sgbm->compute(left, right, raw);
  if (ms) *ms = watch.ElapsedMs();
  cv::Mat d;
  raw.convertTo(d, CV_32F, 1.0 / 16.0);
  const float invalid = static_cast<float>(min_d - 1);
  for (int y = 0; y < d.rows; ++y) {
    float* r = d.ptr<float>(y);
    int first = 0;
    while (first < d.cols && r[first] <= invalid) ++first;
    if (first == d.cols) continue;
    for (int x = 0; x < first; ++x) r[x] = r[first];
    for (int x = first + 1; x < d.cols; ++x) {
      if (r[x] <= invalid) r[x] = r[x - 1];
    }
  }
  return d;
}

std::string Fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// CPU time of the whole process (all threads), ms: on a shared machine wall time also measures
// the neighbours.
double CpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

long PeakRssMb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6)) / 1024;
  }
  return -1;
}

struct Row {
  std::string matcher;
  std::string region;
  DisparityErrors e;
  double ms;
};

std::string g_pair_filter;  // --pair
std::vector<std::pair<std::string, std::string>> g_option_overrides;  // --set

MatchOptions OursOptions(const std::string& method) {
  MatchOptions o;
  o.method = method;
  OptionSet set;
  o.Describe(set);
  for (const auto& [name, value] : g_option_overrides) set.Set(name, value);
  o.Check();
  return o;
}

void PrintMiddlebury(const std::string& data_dir) {
  const std::vector<std::string> pairs = {"middlebury-tsukuba", "middlebury-venus",
                                          "middlebury-teddy", "middlebury-aloe-opencv"};
  const std::vector<double> thresholds = {0.5, 1.0, 2.0};
  std::cout << "### Middlebury (dense maps, every pixel of the mask counts)\n\n";
  for (const auto& name : pairs) {
    if (!g_pair_filter.empty() && name.find(g_pair_filter) == std::string::npos) continue;
    const MiddleburyPair pair = LoadMiddleburyPair(data_dir + "/" + name);
    std::vector<Row> rows;
    auto add = [&](const std::string& matcher, const cv::Mat& d, double ms) {
      for (const auto& [region, mask] : pair.masks) {
        rows.push_back({matcher, region, EvaluateDisparity(d, pair.ground_truth, mask, thresholds), ms});
      }
    };
    for (const char* method : {"proposed", "integer", "parabola", "gaussian"}) {
      if (!g_pair_filter.empty() && std::string(method) != "proposed") continue;
      MatchOptions o = OursOptions(method);
      Stopwatch watch;
      MatchResult r = Match(pair.left, pair.right, 0, pair.num_disparities - 1, o);
      const double ms = watch.ElapsedMs();
      add(std::string("ours ") + method, DensifyForEvaluation(r.disparity), ms);
      if (std::string(method) != "proposed") continue;
      // The option for scenes with depth edges (off by default; core/stereo/cost_filter.h).
      o.cost_filter_radius_px = 9;
      watch.Restart();
      r = Match(pair.left, pair.right, 0, pair.num_disparities - 1, o);
      add("ours proposed + option cost_filter_radius_px 9", DensifyForEvaluation(r.disparity),
          watch.ElapsedMs());
      // ... with its segment planes (core/stereo/segment_planes.h).
      o.cost_filter_segment_min_area_px = 100;
      watch.Restart();
      r = Match(pair.left, pair.right, 0, pair.num_disparities - 1, o);
      add("ours proposed + option cost_filter_radius_px 9 + segment planes 100", DensifyForEvaluation(r.disparity),
          watch.ElapsedMs());
    }
    double sgbm_ms = 0;
    cv::Mat sgbm = SgbmDense(pair.left, pair.right, 0, pair.num_disparities, &sgbm_ms);
    add("OpenCV SGBM_3WAY dense", sgbm, sgbm_ms);
    std::cout << "#### " << name << " (" << pair.left.cols << " x " << pair.left.rows
              << ", disparities 0.." << pair.num_disparities - 1 << ")\n\n"
              << "| matcher | region | bad>0.5 % | bad>1 % | bad>2 % | RMS px | time ms |\n"
              << "|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      std::cout << "| " << r.matcher << " | " << r.region << " | " << Fixed(r.e.bad_percent[0], 2)
                << " | " << Fixed(r.e.bad_percent[1], 2) << " | " << Fixed(r.e.bad_percent[2], 2)
                << " | " << Fixed(r.e.rms, 3) << " | " << Fixed(r.ms, 0) << " |\n";
    }
    std::cout << "\n" << std::flush;
  }
}

// --phase2-max-pixels: the large plane's matcher setting (negative = the default).
double g_phase2_max_pixels = -1;
// --refits-per-level / --iterations: the same for the phase-2 schedule (negative = the default).
int g_refits_per_level = -1, g_iterations = -1;

void PrintLarge(double scale, bool baselines, int reps) {
  SyntheticPlaneSpec spec;
  spec.size = cv::Size(static_cast<int>(3888 * scale), static_cast<int>(2592 * scale));
  // The reference rig after rectification: a large offset, a small range (~60 px) over the
  // specimen.
  spec.d0 = 300.0 * scale;
  spec.dx = 40.0 / 3888.0;
  spec.dy = 20.0 / 2592.0;
  spec.seed = 7;
  const SyntheticPair pair = MakeSlantedPlanePair(spec);
  const int min_d = static_cast<int>(std::floor(spec.d0)) - 8;
  const int num_d = 80;  // SGBM needs a multiple of 16; ours gets the same range
  const int max_d = min_d + num_d - 1;
  std::cout << "### Synthetic slanted plane (" << spec.size.width << " x "
            << spec.size.height << ", disparity " << spec.d0 << " + " << spec.dx << " x + "
            << spec.dy << " y, search " << min_d << ".." << max_d << ")\n\n"
            << "| matcher | wall ms | CPU ms | RMS error px | bad>0.5 % | valid % | peak RSS MB |\n"
            << "|---|---|---|---|---|---|---|\n";
  // Compare where both views see the plane (leave out the left border the right view misses).
  cv::Mat mask(spec.size, CV_8U, cv::Scalar(255));
  mask.colRange(0, std::min(spec.size.width, max_d + 8)).setTo(0);
  const std::vector<double> thresholds = {0.5};
  auto row = [&](const std::string& name, const cv::Mat& d, double ms, double cpu, double valid) {
    const DisparityErrors e = EvaluateDisparity(d, pair.disparity, mask, thresholds);
    std::cout << "| " << name << " | " << Fixed(ms, 0) << " | " << Fixed(cpu, 0) << " | "
              << Fixed(e.rms, 4) << " | "
              << Fixed(e.bad_percent[0], 2) << " | " << Fixed(valid * 100.0, 1) << " | "
              << PeakRssMb() << " |\n" << std::flush;
  };
  std::vector<std::string> methods = {"proposed"};
  if (baselines) {
    methods.push_back("integer");
    methods.push_back("parabola");
    methods.push_back("gaussian");
  }
  for (const auto& m : methods) {
    MatchOptions o = OursOptions(m);
    if (g_phase2_max_pixels >= 0) o.phase2_max_pixels = g_phase2_max_pixels;
    if (g_refits_per_level >= 0) o.refits_per_level = g_refits_per_level;
    if (g_iterations >= 0) o.iterations_per_level = g_iterations;
    for (int rep = 0; rep < (m == "proposed" ? reps : 1); ++rep) {
      const double cpu0 = CpuMs();
      Stopwatch watch;
      MatchResult r = Match(pair.left, pair.right, min_d, max_d, o);
      const double ms = watch.ElapsedMs();
      const double cpu = CpuMs() - cpu0;
      if (rep == 0 && m == "proposed") {
        std::cerr << "stages (ms):";
        for (const auto& [stage, t] : r.timings_ms) std::cerr << " " << stage << "=" << Fixed(t, 0);
        std::cerr << "\n";
      }
      row("ours " + m + (m == "proposed" ? " (run " + std::to_string(rep + 1) + ")" : ""),
          r.disparity, ms, cpu, r.valid_fraction);
    }
  }
  for (int rep = 0; rep < reps; ++rep) {
    double ms = 0;
    const double cpu0 = CpuMs();
    cv::Mat d = SgbmDense(pair.left, pair.right, min_d, num_d, &ms);
    const double cpu = CpuMs() - cpu0;
    row("OpenCV SGBM_3WAY (run " + std::to_string(rep + 1) + ")", d, ms, cpu, 1.0);
  }
  std::cout << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = std::string(FABRICQA_SHARED_DIR) + "/data/stereo";
  double large_scale = 1.0;
  bool large = true, middlebury = true, baselines = true;
  int reps = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--set" && i + 1 < argc) {
      const std::string assignment = argv[++i];
      const auto eq = assignment.find('=');
      if (eq == std::string::npos) {
        std::cerr << "--set wants NAME=VALUE, got '" << assignment << "'\n";
        return 2;
      }
      g_option_overrides.emplace_back(assignment.substr(0, eq), assignment.substr(eq + 1));
    }
    else if (a == "--large-scale" && i + 1 < argc) large_scale = std::stod(argv[++i]);
    else if (a == "--skip-large") large = false;
    else if (a == "--reps" && i + 1 < argc) reps = std::stoi(argv[++i]);
    else if (a == "--skip-middlebury") middlebury = false;
    else if (a == "--skip-baselines-large") baselines = false;
    else if (a == "--phase2-max-pixels" && i + 1 < argc) g_phase2_max_pixels = std::stod(argv[++i]);
    else if (a == "--refits-per-level" && i + 1 < argc) g_refits_per_level = std::stoi(argv[++i]);
    else if (a == "--iterations" && i + 1 < argc) g_iterations = std::stoi(argv[++i]);
    else if (a == "--pair" && i + 1 < argc) g_pair_filter = argv[++i];
    else if (a == "--retain-heap") {
      fabricqa::RetainFreedMemory();
    }
    else {
      std::cerr << "usage: fabricqa-bench-stereo [--data DIR] [--large-scale S] [--skip-large] "
                   "[--skip-middlebury] [--skip-baselines-large] [--reps N] [--phase2-max-pixels N] [--refits-per-level N] "
                   "[--iterations N] [--retain-heap] [--pair NAME] [--set NAME=VALUE]...\n";
      return 2;
    }
  }
  try {
    OursOptions("proposed");  // a bad --set fails here, before anything runs
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  std::cout << "OpenCV " << CV_VERSION << ", " << cv::getNumThreads() << " threads\n\n";
  if (middlebury) PrintMiddlebury(data);
  if (large) PrintLarge(large_scale, baselines, reps);
  return 0;
}
