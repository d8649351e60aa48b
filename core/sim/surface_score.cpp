#include "core/sim/surface_score.h"

#include <algorithm>
#include <vector>

namespace fabricqa::sim {

SurfaceScore ScoreSurfaceAgainstTruth(const cv::Mat& xyz, const cv::Mat& truth_xyz, const Specimen& specimen,
                                      const VirtualRig& rig, cv::Mat* error_map) {
  if (error_map) error_map->create(xyz.size(), CV_32F), error_map->setTo(NAN);
  const cv::Matx33d Rt = rig.world_to_left_R().t();
  const cv::Vec3d t = rig.world_to_left_t();
  const double rim = specimen.edge_zone_mm() + 3.0;
  const cv::Size2d size = specimen.spec().size_mm;
  std::vector<double> errors;
  long on_specimen = 0, considered = 0, valid = 0;
  for (int r = 0; r < xyz.rows; ++r) {
    for (int c = 0; c < xyz.cols; ++c) {
      const cv::Vec3f tp = truth_xyz.at<cv::Vec3f>(r, c);
      if (!std::isfinite(tp[2])) continue;
      const cv::Vec3d tw = Rt * (cv::Vec3d(tp) - t);
      if (std::abs(tw[0]) > size.width / 2 - rim || std::abs(tw[1]) > size.height / 2 - rim) continue;
      ++on_specimen;
      const cv::Point2d pr = rig.right().Project(tw);
      if (pr.x < 8 || pr.y < 8 || pr.x > rig.image_size().width - 9 || pr.y > rig.image_size().height - 9) continue;
      ++considered;
      const cv::Vec3f p = xyz.at<cv::Vec3f>(r, c);
      if (!std::isfinite(p[2])) {
        if (error_map) error_map->at<float>(r, c) = INFINITY;  // a hole on the specimen
        continue;
      }
      ++valid;
      const cv::Vec3d w = Rt * (cv::Vec3d(p) - t);
      errors.push_back(-w[2] - specimen.Height(w[0], w[1]));
      if (error_map) error_map->at<float>(r, c) = static_cast<float>(errors.back());
    }
  }
  SurfaceScore s;
  s.valid = considered ? static_cast<double>(valid) / considered : 0;
  s.right_visible = on_specimen ? static_cast<double>(considered) / on_specimen : 0;
  if (errors.empty()) return s;
  double sq = 0;
  std::vector<double> abs_errors;
  abs_errors.reserve(errors.size());
  for (double e : errors) {
    sq += e * e;
    abs_errors.push_back(std::abs(e));
  }
  std::sort(abs_errors.begin(), abs_errors.end());
  s.rms_mm = std::sqrt(sq / errors.size());
  s.median_abs_mm = abs_errors[abs_errors.size() / 2];
  s.p95_abs_mm = abs_errors[abs_errors.size() * 95 / 100];
  return s;
}

}  // namespace fabricqa::sim
