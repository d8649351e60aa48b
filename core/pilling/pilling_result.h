#pragma once
// What the pilling measurement finds: fibre clusters (pills and fuzz), the specimen's surface
// features (thesis' six and ISO 25178), and what the viewer draws.
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/json.h"
#include "core/pilling/bspline_leveling.h"

namespace fabricqa {

enum class ClusterKind { kPill, kFuzz };
const char* ClusterKindName(ClusterKind kind);

struct FibreCluster {
  ClusterKind kind = ClusterKind::kFuzz;
  cv::Point2d center_px;        // area centroid, height-map (col, row)
  cv::Point2d center_mm;        // plane coordinates (u, v)
  cv::Vec3d center_left_mm;     // the centre on the surface, left camera frame (HeightMap::ToLeftCamera)
  cv::Point peak_px;            // where the (smoothed) leveled surface is highest
  double area_mm2 = 0;          // projected area above the reference plane
  double height_mm = 0;         // peak above the fabric level (leveled mean outside clusters)
  double height_above_reference_mm = 0;  // peak above the reference plane (thesis' cluster height)
  bool yarn_relief_on_top = false;  // the yarn relief shows on the cluster: height read from the
                                    // de-textured surface (yarn_texture.h), else from the leveled one
  cv::Rect bbox_px;
  std::vector<cv::Point2f> outline_px;   // closed polygon in height-map coordinates
};

struct PillingFeatures {
  // Thesis §5.2.1 (Sa is the thesis' total cluster area, not ISO's arithmetic mean height).
  double Rq_mm = 0, Sk = 0, tp = 0;
  int Np = 0;
  double Sa_mm2 = 0, Ha_mm = 0;
  // The same normalized by the analysed area, so that models transfer between specimen sizes.
  double Np_per_cm2 = 0, Sa_percent = 0;
  // ISO 25178-2 on the leveled surface.
  double Sq_mm = 0, Ssk = 0, Sku = 0, Sp_mm = 0, Sv_mm = 0, Sz_mm = 0, Smr = 0;
  int pill_count = 0, fuzz_count = 0;
  double pills_per_cm2 = 0, fuzz_per_cm2 = 0;
  double pill_mean_height_mm = 0, pill_mean_area_mm2 = 0;
  // Fuzz (the clusters too low or too small to be pills), for the Cotton Incorporated fuzzing
  // scale: the share of the analysed area they cover, and their heights above the fabric level.
  double fuzz_coverage_percent = 0;
  double fuzz_mean_height_mm = 0, fuzz_p90_height_mm = 0, fuzz_mean_area_mm2 = 0;
};

// Feature names usable in grade models and feature tables, and their values.
const std::vector<std::string>& PillingFeatureNames();
double PillingFeatureValue(const PillingFeatures& features, const std::string& name);  // throws kUsage
std::vector<double> PillingFeatureVector(const PillingFeatures& features, const std::vector<std::string>& names);

struct PillingOverlay {
  double reference_height_mm = 0;   // reference plane in leveled heights (leveled zero = spline),
                                    // over the de-textured surface when the yarn relief is removed
  double reference_offset_mm = 0;   // the plane above the leveled mean
  double fabric_level_mm = 0;       // leveled mean outside the clusters
  double leveled_mean_mm = 0;
  cv::Mat leveling_grid_mm;         // CV_32F: the leveling surface every grid_step_px samples
  double grid_step_px = 1;
};

struct PillingResult {
  PillingFeatures features;
  std::vector<FibreCluster> clusters;  // pills and fuzz, ordered by decreasing height
  PillingOverlay overlay;
  LevelingSurface leveling;
  cv::Mat leveled_mm;                  // CV_32F, NaN outside the analysed region
  cv::Mat cluster_mask;                // CV_8U, 255 = cluster above the reference plane
  double analysed_area_cm2 = 0;
  double texture_relief_mm = 0;        // yarn relief crest height (spectral) or median - P_low
  int texture_peaks = 0;               // spectral peaks of the periodic yarn relief (0: none found)
  double texture_period_mm = 0;        // period of the strongest one
  std::string reference_source;        // how the reference plane was chosen
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> timings_ms;
};

// The "pilling" object of result.json (CONTRACTS.md: Rq_mm, Sk, tp, Np, Sa_mm2, Ha_mm; the
// caller adds "grade") with the extra features and the reference plane.
Json PillingFeaturesJson(const PillingResult& result);
// The "fuzzing" object of result.json: coverage_percent, clusters_per_cm2, mean_height_mm,
// p90_height_mm, mean_area_mm2 (fuzz clusters only); the caller adds "grade".
Json FuzzingFeaturesJson(const PillingResult& result);
// Clusters as JSON objects (pills only unless include_fuzz): map_px, center_mm, left_camera_mm,
// area_mm2, height_mm, height_above_reference_mm, kind. The pipeline adds left_px.
Json ClustersJson(const PillingResult& result, bool include_fuzz);
// Outlines, reference plane and the coarse leveling grid for the viewer.
Json PillingOverlayJson(const PillingResult& result);

}  // namespace fabricqa
