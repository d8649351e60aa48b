#include "core/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/calib3d.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/pfm.h"
#include "core/common/stopwatch.h"
#include "core/surface/height_map.h"

namespace fabricqa::sim {
namespace {

Json Vec(const cv::Vec3d& v) { return std::vector<double>{v[0], v[1], v[2]}; }
Json Mat33(const cv::Matx33d& m) { return std::vector<double>(m.val, m.val + 9); }
Json Point(const cv::Point2d& p) { return std::vector<double>{p.x, p.y}; }

Json Pose(const cv::Matx33d& R, const cv::Vec3d& t) {
  Json j = Json::MakeObject();
  j["R"] = Mat33(R);
  j["t"] = Vec(t);
  cv::Vec3d rvec;
  cv::Rodrigues(R, rvec);
  j["rvec"] = Vec(rvec);
  return j;
}

// World point of the surface at (x, y): (x, y, w = -h).
cv::Vec3d SurfacePoint(const Specimen& s, cv::Point2d p) { return {p.x, p.y, -s.Height(p.x, p.y)}; }

std::string Indexed(const std::string& stem, int i) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s_%02d.png", stem.c_str(), i + 1);
  return buffer;
}

}  // namespace

const std::vector<std::string>& SimSceneNames() {
  static const std::vector<std::string> names{"plane", "wrinkle", "pilling", "calib"};
  return names;
}

SimulationSpec SimulationSpec::Seeded() const {
  SimulationSpec s = *this;
  s.specimen.seed = seed;
  s.rig.seed = seed;
  return s;
}

void SimulationSpec::Check() const {
  const auto& names = SimSceneNames();
  CheckOption(std::find(names.begin(), names.end(), scene) != names.end(), "scene", "one of plane, wrinkle, pilling, calib");
  specimen.Check();
  rig.Check();
  render.Check();
  if (scene == "calib") {
    target.Check();
    CheckOption(views >= 1 && views <= 200, "views", "in [1, 200]");
  }
  CheckOption(height_grid_mm == 0 || (height_grid_mm >= 0.01 && height_grid_mm <= 1), "height_grid_mm",
              "0 (automatic) or in [0.01, 1] mm");
  CheckOption(truth_spacing_mm >= 0.02 && truth_spacing_mm <= 5, "truth_spacing_mm", "in [0.02, 5] mm");
}

double AutoHeightGridMm(const VirtualRig& rig) {
  return std::clamp(0.7 * rig.pixel_footprint_mm(), 0.04, 0.1);
}

std::shared_ptr<SpecimenScene> BuildSpecimenScene(const SimulationSpec& spec, const VirtualRig& rig) {
  auto specimen = std::make_shared<const Specimen>(GenerateSpecimen(spec.specimen));
  const double grid = spec.height_grid_mm > 0 ? spec.height_grid_mm : AutoHeightGridMm(rig);
  return std::make_shared<SpecimenScene>(specimen, grid);
}

Json PillsJson(const Specimen& specimen, const VirtualRig& rig) {
  Json j = Json::MakeObject();
  j["reference_level_mm"] = specimen.relief_amplitude_mm();
  j["relief_crest_mm"] = specimen.relief_crest_mm();
  j["reference_level_note"] =
      "pill areas are footprints where the pill bump exceeds the yarn relief amplitude (the texture's reference level)";
  Json list = Json::MakeArray();
  for (const TruthPill& p : specimen.pills()) {
    Json o = Json::MakeObject();
    o["center_mm"] = Point(p.center_mm);
    o["height_mm"] = p.height_mm;
    o["height_above_reference_mm"] = p.height_above_reference_mm;
    // The top with the fuzz the pill stands on (what the measurement reads from the fabric level).
    o["top_above_base_mm"] = p.top_above_base_mm;
    o["radius_mm"] = p.radius_mm;
    o["area_mm2"] = p.area_mm2;
    o["area_above_crest_mm2"] = p.area_above_crest_mm2;  // footprint above the yarn's highest crest
    const cv::Vec3d top = SurfacePoint(specimen, p.center_mm);
    o["top_height_mm"] = -top[2];
    o["left_px"] = Point(rig.left().Project(top));
    o["right_px"] = Point(rig.right().Project(top));
    list.PushBack(std::move(o));
  }
  j["count"] = static_cast<int>(specimen.pills().size());
  j["pills"] = std::move(list);
  Json fuzz = Json::MakeArray();
  for (const TruthFuzz& f : specimen.fuzz()) {
    Json o = Json::MakeObject();
    o["center_mm"] = Point(f.center_mm);
    o["height_mm"] = f.height_mm;
    o["radius_mm"] = f.radius_mm;
    o["left_px"] = Point(rig.left().Project(SurfacePoint(specimen, f.center_mm)));
    fuzz.PushBack(std::move(o));
  }
  j["fuzz"] = std::move(fuzz);
  return j;
}

Json WrinklesJson(const Specimen& specimen, const VirtualRig& rig) {
  Json j = Json::MakeObject();
  Json list = Json::MakeArray();
  double total_length = 0;
  for (const TruthWrinkle& w : specimen.wrinkles()) {
    Json o = Json::MakeObject();
    o["type"] = WrinkleTypeName(w.type);
    o["amplitude_mm"] = w.amplitude_mm;
    o["width_mm"] = w.width_mm;
    o["length_mm"] = w.length_mm;
    o["profile_exponent"] = w.profile_exponent;
    Json arc = Json::MakeObject();
    arc["center_mm"] = Point(w.arc_center_mm);
    arc["radius_mm"] = w.arc_radius_mm;
    arc["mid_angle_rad"] = w.arc_mid_rad;
    arc["half_angle_rad"] = w.arc_half_rad;
    o["arc"] = std::move(arc);
    Json mm = Json::MakeArray(), px = Json::MakeArray();
    for (const cv::Point2d& p : w.polyline_mm) {
      mm.PushBack(Point(p));
      px.PushBack(Point(rig.left().Project(SurfacePoint(specimen, p))));
    }
    o["polyline_mm"] = std::move(mm);
    o["polyline_left_px"] = std::move(px);
    total_length += w.length_mm;
    list.PushBack(std::move(o));
  }
  const double area_cm2 = specimen.spec().size_mm.area() / 100.0;
  j["count"] = static_cast<int>(specimen.wrinkles().size());
  j["total_length_mm"] = total_length;
  j["density_mm_per_cm2"] = total_length / area_cm2;
  j["specimen_area_cm2"] = area_cm2;
  j["profile"] = "h = +-A cos(pi d / W)^p for |d| < W/2 (d: distance from the arc), full A over the middle half "
                 "of the length, smoothstep fade to 0 over each outer quarter";
  j["wrinkles"] = std::move(list);
  return j;
}

Json TargetPosesJson(const SimTargetSpec& target, const std::vector<TargetPose>& poses, const VirtualRig& rig) {
  Json j = Json::MakeObject();
  Json t = Json::MakeObject();
  t["type"] = target.type;
  t["cols"] = target.cols;
  t["rows"] = target.rows;
  t["spacing_mm"] = target.spacing;
  t["diameter_mm"] = target.diameter;
  t["fold_offset_mm"] = target.fold_offset;
  t["text"] = target.Text();
  j["target"] = std::move(t);
  const std::vector<cv::Point3d> object = SimTargetObjectPoints(target);
  Json obj = Json::MakeArray();
  for (const auto& p : object) obj.PushBack(std::vector<double>{p.x, p.y, p.z});
  j["object_points_mm"] = std::move(obj);
  j["convention"] = "X_world = R X_target + t; X_camera = R X_target + t for target_to_left/right; rvec = Rodrigues(R); "
                    "image points: exact projections (distorted) of the object points, pixel centres at integers";
  Json views = Json::MakeArray();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Json v = Json::MakeObject();
    v["left_image"] = Indexed("left", static_cast<int>(i));
    v["right_image"] = Indexed("right", static_cast<int>(i));
    v["target_to_world"] = Pose(poses[i].R, poses[i].t);
    for (int c = 0; c < 2; ++c) {
      const VirtualCamera& cam = rig.camera(c);
      v[c == 0 ? "target_to_left" : "target_to_right"] = Pose(cam.R * poses[i].R, cam.R * poses[i].t + cam.t);
      Json pts = Json::MakeArray();
      for (const auto& p : object) pts.PushBack(Point(cam.Project(poses[i].R * cv::Vec3d(p.x, p.y, p.z) + poses[i].t)));
      v[c == 0 ? "image_points_left" : "image_points_right"] = std::move(pts);
    }
    views.PushBack(std::move(v));
  }
  j["views"] = std::move(views);
  return j;
}

Json WriteSimulation(const SimulationSpec& input, const std::string& out_dir, const RenderProgress& progress) {
  const SimulationSpec spec = input.Seeded();
  spec.Check();
  Stopwatch total;
  namespace fs = std::filesystem;
  const fs::path out(out_dir), truth = out / "truth";
  std::error_code ec;
  fs::create_directories(truth, ec);
  if (ec) ThrowBadInput("cannot create output folder '" + truth.string() + "': " + ec.message());

  Json summary = Json::MakeObject();
  Json timings = Json::MakeObject();
  Json files = Json::MakeArray();
  auto note = [&](const fs::path& p) { files.PushBack(p.string()); };
  auto report = [&](double f, const std::string& stage) {
    if (progress) progress(std::min(1.0, f), stage);
  };

  Stopwatch clock;
  const VirtualRig rig(spec.rig);
  const Renderer renderer(rig, spec.render);
  timings["rig_ms"] = clock.ElapsedMs();
  const StereoCalibration calibration = rig.Calibration();
  WriteCalibration((out / "calib.yaml").string(), calibration);
  note(out / "calib.yaml");

  Json scene_json = Json::MakeObject();
  scene_json["scene"] = spec.scene;
  scene_json["seed"] = std::to_string(spec.seed);
  scene_json["world_frame"] = "x right, y down as seen from above, w into the table (h = -w up), origin at the "
                              "specimen centre, table plane h = 0, mm";
  scene_json["world_to_left"] = Pose(rig.left().R, rig.left().t);
  scene_json["world_to_right"] = Pose(rig.right().R, rig.right().t);
  scene_json["flash_world_mm"] = Vec(rig.flash_world());
  scene_json["pixel_footprint_mm"] = rig.pixel_footprint_mm();

  double render_ms[2] = {0, 0};
  if (spec.scene == "calib") {
    clock.Restart();
    const std::vector<TargetPose> poses = RandomTargetPoses(rig, spec.target, spec.views, spec.seed);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const TargetScene scene(spec.target, poses[i], spec.seed);
      for (int c = 0; c < 2; ++c) {
        Stopwatch view_clock;
        const double base = (2.0 * i + c) / (2.0 * poses.size());
        const cv::Mat radiance = renderer.RenderRadiance(scene, c, nullptr, [&](double f, const std::string& stage) {
          report(base + f / (2.0 * poses.size()), stage + ", view " + std::to_string(i + 1));
        });
        const cv::Mat image = renderer.ApplySensor(radiance, c, spec.seed * 1000 + i);
        render_ms[c] += view_clock.ElapsedMs();
        const fs::path path = out / Indexed(c == 0 ? "left" : "right", static_cast<int>(i));
        WriteImageAtomically(path.string(), image);
        note(path);
      }
    }
    WriteFileAtomically((truth / "target_poses.json").string(), TargetPosesJson(spec.target, poses, rig).Dump(2) + "\n");
    note(truth / "target_poses.json");
    summary["views"] = static_cast<int>(poses.size());
    summary["target"] = spec.target.Text();
    scene_json["target"] = spec.target.Text();
  } else {
    clock.Restart();
    const std::shared_ptr<SpecimenScene> scene = BuildSpecimenScene(spec, rig);
    const Specimen& specimen = scene->specimen();
    timings["scene_ms"] = clock.ElapsedMs();
    const RenderedPair pair = renderer.RenderPair(*scene, spec.seed, [&](double f, const std::string& stage) {
      report(0.9 * f, stage);
    });
    render_ms[0] = pair.left.render_ms;
    render_ms[1] = pair.right.render_ms;
    clock.Restart();
    WriteImageAtomically((out / "left.png").string(), pair.left.image);
    WriteImageAtomically((out / "right.png").string(), pair.right.image);
    note(out / "left.png");
    note(out / "right.png");

    WritePfm((truth / "xyz_left.pfm").string(), pair.left.xyz);
    note(truth / "xyz_left.pfm");
    std::vector<cv::Mat> channels;
    cv::split(pair.left.xyz, channels);
    WritePfm((truth / "depth_left.pfm").string(), channels[2]);
    note(truth / "depth_left.pfm");
    const HeightMap map = SampleHeightMap(specimen, spec.truth_spacing_mm, rig.world_to_left_R(), rig.world_to_left_t());
    WriteHeightMap((truth / "height.pfm").string(), (truth / "height.json").string(), map);
    note(truth / "height.pfm");
    note(truth / "height.json");
    WriteFileAtomically((truth / "pills.json").string(), PillsJson(specimen, rig).Dump(2) + "\n");
    note(truth / "pills.json");
    WriteFileAtomically((truth / "wrinkles.json").string(), WrinklesJson(specimen, rig).Dump(2) + "\n");
    note(truth / "wrinkles.json");

    const SpecimenSpec& s = specimen.spec();
    Json sj = Json::MakeObject();
    sj["texture"] = s.texture;
    sj["wrinkle_severity"] = s.wrinkle_severity;
    sj["pilling_grade"] = s.pilling_grade;
    sj["tilt_deg"] = s.tilt_deg;
    sj["drape_mm"] = s.drape_mm;
    sj["size_mm"] = std::vector<double>{s.size_mm.width, s.size_mm.height};
    sj["yarn_relief"] = s.yarn_relief;
    sj["relief_amplitude_mm"] = s.yarn_relief ? specimen.relief_amplitude_mm() : 0.0;
    sj["relief_period_mm"] = specimen.relief_period_mm();
    sj["thickness_mm"] = Specimen::kThicknessMm;
    sj["edge_zone_mm"] = Specimen::kEdgeZoneMm;
    scene_json["specimen"] = std::move(sj);
    Json grid = Json::MakeObject();
    grid["spacing_mm"] = scene->field().spacing();
    grid["interpolation_rms_mm"] = scene->interpolation_rms_mm();
    grid["interpolation_max_mm"] = scene->interpolation_max_mm();
    grid["note"] = "images and xyz_left show the bicubic interpolation of the height function on this grid; "
                   "height.pfm samples the function itself";
    scene_json["rendered_height_grid"] = grid;
    summary["pills"] = static_cast<int>(specimen.pills().size());
    summary["wrinkles"] = static_cast<int>(specimen.wrinkles().size());
    summary["height_grid_mm"] = scene->field().spacing();
    int valid = 0;
    for (int r = 0; r < channels[2].rows; ++r) {
      const float* z = channels[2].ptr<float>(r);
      for (int c = 0; c < channels[2].cols; ++c) valid += std::isfinite(z[c]) ? 1 : 0;
    }
    summary["specimen_pixel_fraction"] = static_cast<double>(valid) / channels[2].total();
    timings["write_ms"] = clock.ElapsedMs();
  }
  WriteFileAtomically((truth / "scene.json").string(), scene_json.Dump(2) + "\n");
  note(truth / "scene.json");
  report(1.0, "done");

  timings["render_left_ms"] = render_ms[0];
  timings["render_right_ms"] = render_ms[1];
  timings["total_ms"] = total.ElapsedMs();
  summary["scene"] = spec.scene;
  summary["image_size"] = std::vector<int>{rig.image_size().width, rig.image_size().height};
  summary["baseline_mm"] = calibration.baseline_mm();
  summary["seed"] = std::to_string(spec.seed);
  summary["out"] = out.string();
  summary["files"] = std::move(files);
  summary["timings_ms"] = std::move(timings);
  return summary;
}

}  // namespace fabricqa::sim
