#include "core/surface/ply_writer.h"

#include <cmath>
#include <array>
#include <cstring>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

template <typename T>
void Append(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

void WriteHeightMapPly(const std::string& path, const HeightMap& map, int step) {
  if (map.empty()) ThrowBadInput("cannot write '" + path + "': the height map is empty");
  if (step < 1) ThrowUsage("mesh step must be at least 1");
  const int cols = (map.cols() - 1) / step + 1, rows = (map.rows() - 1) / step + 1;
  std::vector<int> index(static_cast<std::size_t>(cols) * rows, -1);
  std::string vertices, faces;
  int vertex_count = 0, face_count = 0;
  for (int j = 0; j < rows; ++j) {
    const float* h = map.height_mm.ptr<float>(j * step);
    for (int i = 0; i < cols; ++i) {
      const float height = h[i * step];
      if (!std::isfinite(height)) continue;
      const cv::Vec3d X = map.ToLeftCamera(i * step, j * step, height);
      Append(vertices, static_cast<float>(X[0]));
      Append(vertices, static_cast<float>(X[1]));
      Append(vertices, static_cast<float>(X[2]));
      Append(vertices, height);
      index[static_cast<std::size_t>(j) * cols + i] = vertex_count++;
    }
  }
  for (int j = 0; j + 1 < rows; ++j) {
    for (int i = 0; i + 1 < cols; ++i) {
      const int a = index[j * cols + i], b = index[j * cols + i + 1];
      const int c = index[(j + 1) * cols + i], d = index[(j + 1) * cols + i + 1];
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      // Counter-clockwise seen from the cameras (heights point towards them).
      for (const auto& tri : {std::array<int, 3>{a, c, b}, std::array<int, 3>{b, c, d}}) {
        Append(faces, static_cast<uint8_t>(3));
        for (int v : tri) Append(faces, static_cast<int32_t>(v));
        ++face_count;
      }
    }
  }
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment FabricQA height map, left camera frame, mm\n"
      "element vertex " + std::to_string(vertex_count) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty float quality\n"
      "element face " + std::to_string(face_count) +
      "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + vertices.size() + faces.size());
  out += vertices;
  out += faces;
  WriteFileAtomically(path, out);
}

}  // namespace fabricqa
