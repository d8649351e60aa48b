#pragma once
// The specimen's surface as the measurement modules see it: heights in mm above the fitted base
// plane, sampled on a regular grid in that plane. Written as height.pfm + height.json
// (CONTRACTS.md).
#include <string>

#include <opencv2/core.hpp>

namespace fabricqa {

struct HeightMap {
  cv::Mat height_mm;          // CV_32FC1; NaN where the surface is unknown
  double spacing_mm = 0.1;    // grid spacing, the same along both axes
  cv::Point2d origin_mm;      // plane coordinates (u, v) of sample (col 0, row 0)
  // The plane frame is right-handed: u along the left image's rows (right), v along its columns
  // (down), w = u x v pointing INTO the table, so the map reads like the photo. Height is
  // measured towards the cameras: h = -w. A point (u, v, h) is X = R (u, v, -h) + t in the left
  // camera frame (mm). R is a proper rotation, so renderers keep their triangle winding.
  cv::Matx33d plane_to_left_R = cv::Matx33d::eye();
  cv::Vec3d plane_to_left_t;

  int cols() const { return height_mm.cols; }
  int rows() const { return height_mm.rows; }
  bool empty() const { return height_mm.empty(); }
  // Plane coordinates of a sample centre.
  cv::Point2d PlanePoint(double col, double row) const {
    return {origin_mm.x + col * spacing_mm, origin_mm.y + row * spacing_mm};
  }
  cv::Vec3d ToLeftCamera(double col, double row, double height) const {
    const cv::Point2d p = PlanePoint(col, row);
    return plane_to_left_R * cv::Vec3d(p.x, p.y, -height) + plane_to_left_t;
  }
  double valid_fraction() const;
};

// height.pfm next to height.json (spacing_mm, origin_mm, plane_to_left {R, t}, size).
void WriteHeightMap(const std::string& pfm_path, const std::string& json_path, const HeightMap& map);
HeightMap ReadHeightMap(const std::string& pfm_path, const std::string& json_path);

}  // namespace fabricqa
