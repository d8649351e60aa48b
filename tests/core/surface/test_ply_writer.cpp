// surface.ply byte for byte: the writer fills its buffers directly (a full-resolution map has
// ~2.2 M faces); the file must stay what the straightforward writer produced.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/surface/ply_writer.h"

namespace fabricqa {
namespace {

template <typename T>
void Append(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// The PLY layout of WriteHeightMapPly's contract, written one value at a time.
std::string ReferencePly(const HeightMap& map, int step) {
  const int cols = (map.cols() - 1) / step + 1, rows = (map.rows() - 1) / step + 1;
  std::vector<int> index(static_cast<std::size_t>(cols) * rows, -1);
  std::string vertices, faces;
  int vertex_count = 0, face_count = 0;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const float height = map.height_mm.at<float>(j * step, i * step);
      if (!std::isfinite(height)) continue;
      const cv::Vec3d X = map.ToLeftCamera(i * step, j * step, height);
      for (double x : {X[0], X[1], X[2]}) Append(vertices, static_cast<float>(x));
      Append(vertices, height);
      index[static_cast<std::size_t>(j) * cols + i] = vertex_count++;
    }
  }
  for (int j = 0; j + 1 < rows; ++j) {
    for (int i = 0; i + 1 < cols; ++i) {
      const int a = index[j * cols + i], b = index[j * cols + i + 1];
      const int c = index[(j + 1) * cols + i], d = index[(j + 1) * cols + i + 1];
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      for (const auto& tri : {std::array<int, 3>{a, c, b}, std::array<int, 3>{b, c, d}}) {
        Append(faces, static_cast<uint8_t>(3));
        for (int v : tri) Append(faces, static_cast<int32_t>(v));
        ++face_count;
      }
    }
  }
  return "ply\nformat binary_little_endian 1.0\ncomment FabricQA height map, left camera frame, mm\n"
         "element vertex " + std::to_string(vertex_count) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty float quality\n"
         "element face " + std::to_string(face_count) +
         "\nproperty list uchar int vertex_indices\nend_header\n" + vertices + faces;
}

HeightMap RandomMap(int cols, int rows, double unknown_share, unsigned seed) {
  HeightMap map;
  map.height_mm.create(rows, cols, CV_32F);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> h(-1.5f, 2.5f), u(0, 1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) map.height_mm.at<float>(r, c) = u(rng) < unknown_share ? NAN : h(rng);
  map.spacing_mm = 0.1;
  map.origin_mm = {-12.5, 7.25};
  map.plane_to_left_R = cv::Matx33d(0.99, -0.1, 0.05, 0.1, 0.99, 0.02, -0.05, -0.02, 0.998);
  map.plane_to_left_t = cv::Vec3d(3, -4, 350);
  return map;
}

TEST(PlyWriter, BytesAreThoseOfTheReferenceLayout) {
  const std::string path = (std::filesystem::temp_directory_path() / "fqa_ply_bytes.ply").string();
  for (const int step : {1, 2, 3}) {
    for (const double unknown : {0.0, 0.2, 1.0}) {
      const HeightMap map = RandomMap(101, 67, unknown, 7 + step);
      WriteHeightMapPly(path, map, step);
      const std::string bytes = ReadFileBytes(path);
      const std::string expected = ReferencePly(map, step);
      EXPECT_EQ(bytes.size(), expected.size()) << "step " << step << ", unknown " << unknown;
      EXPECT_TRUE(bytes == expected) << "step " << step << ", unknown " << unknown;
    }
  }
}

}  // namespace
}  // namespace fabricqa
