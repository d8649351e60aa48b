#include "core/stereo/evaluate.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/common/image_io.h"
#include "core/common/json.h"

namespace fabricqa::stereo {

double DisparityErrors::BadPercent(double threshold) const {
  for (size_t i = 0; i < thresholds.size(); ++i) {
    if (std::abs(thresholds[i] - threshold) < 1e-12) return bad_percent[i];
  }
  throw Error(ErrorKind::kInternal, "bad-pixel threshold " + std::to_string(threshold) +
                                        " was not evaluated");
}

cv::Mat DecodeGroundTruth(const cv::Mat& encoded, double scale, int invalid_value) {
  CV_Assert(encoded.channels() == 1);
  cv::Mat gt;
  encoded.convertTo(gt, CV_32F, 1.0 / scale);
  for (int y = 0; y < encoded.rows; ++y) {
    float* g = gt.ptr<float>(y);
    for (int x = 0; x < encoded.cols; ++x) {
      const int v = encoded.depth() == CV_8U ? encoded.at<uchar>(y, x) : encoded.at<ushort>(y, x);
      if (v == invalid_value) g[x] = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return gt;
}

DisparityErrors EvaluateDisparity(const cv::Mat& estimate, const cv::Mat& gt, const cv::Mat& mask,
                                  const std::vector<double>& thresholds) {
  CV_Assert(estimate.type() == CV_32F && gt.type() == CV_32F && estimate.size() == gt.size());
  CV_Assert(mask.empty() || (mask.type() == CV_8U && mask.size() == gt.size()));
  DisparityErrors e;
  e.thresholds = thresholds;
  std::vector<long long> bad(thresholds.size(), 0);
  double sq = 0.0, abs_sum = 0.0;
  long long finite = 0;
  for (int y = 0; y < gt.rows; ++y) {
    const float* d = estimate.ptr<float>(y);
    const float* g = gt.ptr<float>(y);
    const uchar* m = mask.empty() ? nullptr : mask.ptr<uchar>(y);
    for (int x = 0; x < gt.cols; ++x) {
      if (m && m[x] != 255) continue;
      if (!std::isfinite(g[x])) continue;
      ++e.pixels;
      if (!std::isfinite(d[x])) {
        for (auto& b : bad) ++b;
        continue;
      }
      const double err = std::abs(static_cast<double>(d[x]) - g[x]);
      for (size_t i = 0; i < thresholds.size(); ++i) {
        if (err > thresholds[i]) ++bad[i];
      }
      sq += err * err;
      abs_sum += err;
      ++finite;
    }
  }
  for (long long b : bad) {
    e.bad_percent.push_back(e.pixels ? 100.0 * static_cast<double>(b) / e.pixels : 0.0);
  }
  e.rms = finite ? std::sqrt(sq / finite) : 0.0;
  e.mean_abs = finite ? abs_sum / finite : 0.0;
  return e;
}

cv::Mat DensifyForEvaluation(const cv::Mat& disparity) {
  cv::Mat out = disparity.clone();
  const int w = out.cols;
  for (int y = 0; y < out.rows; ++y) {
    float* d = out.ptr<float>(y);
    const float* s = disparity.ptr<float>(y);
    int x = 0;
    while (x < w) {
      if (std::isfinite(s[x])) {
        ++x;
        continue;
      }
      int end = x;
      while (end < w && !std::isfinite(s[end])) ++end;
      const bool has_left = x > 0, has_right = end < w;
      float fill = std::numeric_limits<float>::infinity();
      if (has_left && has_right) fill = std::min(s[x - 1], s[end]);
      else if (has_left) fill = s[x - 1];
      else if (has_right) fill = s[end];
      for (int i = x; i < end; ++i) d[i] = fill;
      x = end;
    }
  }
  return out;
}

MiddleburyPair LoadMiddleburyPair(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path folder(dir);
  MiddleburyPair pair;
  pair.name = folder.filename().string();
  const Json meta = Json::ReadFile((folder.parent_path() / "datasets.json").string());
  const Json* entry = nullptr;
  for (const auto& d : meta.At("datasets").AsArray()) {
    if (d.At("name").AsString() == pair.name) entry = &d;
  }
  if (!entry) ThrowBadInput("datasets.json has no entry for '" + pair.name + "'");
  pair.gt_scale = entry->At("gt_scale").AsDouble();
  pair.num_disparities = entry->At("num_disparities").AsInt();
  pair.left = ReadImage((folder / "left.png").string(), cv::IMREAD_COLOR);
  pair.right = ReadImage((folder / "right.png").string(), cv::IMREAD_COLOR);
  pair.ground_truth = DecodeGroundTruth(
      ReadImage((folder / "disp_gt.png").string(), cv::IMREAD_UNCHANGED), pair.gt_scale,
      entry->At("gt_invalid").AsInt());
  for (const auto& m : entry->At("masks").AsArray()) {
    const std::string file = m.AsString();
    std::string region = file.substr(5, file.size() - 9);  // mask_<region>.png
    pair.masks.emplace_back(region, ReadImage((folder / file).string(), cv::IMREAD_UNCHANGED));
  }
  if (pair.masks.empty()) pair.masks.emplace_back("validGT", cv::Mat());
  return pair;
}

}  // namespace fabricqa::stereo
