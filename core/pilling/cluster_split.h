#pragma once
// From the binary map above the reference plane to one region per pill (docs/pilling.md §5):
// components are split at their saddles, and a pill standing on a fuzz patch is cut down to its
// dome, the rest of the patch becoming fuzz. Labels are CV_32S, 0 = no cluster.
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

namespace fabricqa {

struct LabelStats {
  int area_px = 0;
  cv::Rect bbox;
  cv::Point2d centroid;  // (col, row)
};

// Area, bounding box and centroid of labels 1..label_count-1 (index 0 unused).
std::vector<LabelStats> ComputeLabelStats(const cv::Mat& labels, int label_count);

// Splits every labelled component at its saddles, a persistence watershed on `surface`: the
// samples are visited from the highest down, each joins the region of its steepest ascent, and
// where two regions meet the one with the lower peak keeps its own label only when that peak
// stands at least prominence_mm above the meeting level (the saddle); else it is merged into the
// other. With `other_surface` (the leveled surface with its yarn relief, `surface` being the
// de-textured one) a split must show on both, and the one with fewer regions draws it: where the
// relief continues over a cluster the de-textured surface is the smooth one, where a fibre ball
// hides it the de-textured surface carries its negative and the leveled one is smooth. New
// regions get labels from label_count on; returns the new label count.
int SplitAtSaddles(const cv::Mat& surface, const cv::Mat& other_surface, cv::Mat& labels, int label_count,
                   const std::vector<LabelStats>& stats, double prominence_mm);

// The level a pill stands on: a quadratic fitted to the surface around its dome, never below the
// fabric level. Heights in the same frame as the surface the fit was made on.
struct PillBase {
  bool local = false;           // false: the fabric level everywhere
  double fabric_level_mm = 0;
  cv::Point origin;             // the pill's peak sample; the quadratic is in samples from it
  int radius_px = 0;            // half the fit window's side: the base is not known beyond it
  double c[6] = {0, 0, 0, 0, 0, 0};  // c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2
  double At(int row, int col) const;
};

// Robust (Tukey, IRLS) quadratic fit of `surface` over a square of window_radius_px around
// `peak`, leaving out the dome with its skirt (within foot_radius_px of the peak, and every sample
// above the middle between peak_mm and the plane) and what stands more than outlier_mm off the
// fit (other pills). Not less: a tighter cut-off rejected the patch itself where it departs from
// a quadratic, and the base fell to the fabric beside it.
PillBase FitPillBase(const cv::Mat& surface, cv::Point peak, double peak_mm, double reference_mm,
                     double fabric_level_mm, int foot_radius_px, int window_radius_px, double outlier_mm);

// The dome of the pill whose top is `peak` in region `id`: the samples reached from the top by
// paths that never climb on `smooth` and stay above base + offset on `surface`, within the base's
// fit window. Without the no-climb rule the part of a patch that rises beside the pill above the
// fitted base would count as dome. CV_8U over `bbox`, 255 = dome.
cv::Mat DomeFootprint(const cv::Mat& surface, const cv::Mat& smooth, const cv::Mat& labels, int id,
                      const cv::Rect& bbox, cv::Point peak, const PillBase& base, double offset);

struct DomeCutOptions {
  double pill_min_height_mm = 0.25;  // regions with a lower top are fuzz and stay whole
  double outlier_mm = 0.1;           // FitPillBase's cut-off
  int min_pixels = 1;                // smaller regions are noise
  int min_ring_px = 10;              // the base's fit window reaches this far beyond the dome's foot
};
struct DomeCut {
  std::vector<PillBase> bases;  // per label; local = false where the region was left whole
  std::vector<char> remainder;  // per label: 1 = what was left of a patch around a dome (fuzz)
};

// Cuts every pill-high region down to its dome (DomeFootprint over its fitted PillBase); the
// rest of each region is relabelled, one new label per connected piece. Updates labels,
// label_count and stats. The no-climb rule is taken on `other_smooth` where
// use_other_surface(id) says so (the yarn relief hidden under the pill: the de-textured surface
// carries its negative there, whose bumps would cut the dome).
DomeCut CutPillsToDomes(const cv::Mat& surface, const cv::Mat& smooth, const cv::Mat& other_smooth, cv::Mat& labels,
                        int& label_count, std::vector<LabelStats>& stats, double reference_mm, double fabric_level_mm,
                        const DomeCutOptions& options, const std::function<bool(int id)>& use_other_surface);

}  // namespace fabricqa
