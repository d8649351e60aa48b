#include "core/surface/ply_writer.h"

#include <cmath>
#include <array>
#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

// Little-endian bytes of `value` at `out` (x86 and ARM Linux are little-endian); returns the end.
template <typename T>
char* Put(char* out, T value) {
  std::memcpy(out, &value, sizeof(T));
  return out + sizeof(T);
}

}  // namespace

void WriteHeightMapPly(const std::string& path, const HeightMap& map, int step) {
  if (map.empty()) ThrowBadInput("cannot write '" + path + "': the height map is empty");
  if (step < 1) ThrowUsage("mesh step must be at least 1");
  const int cols = (map.cols() - 1) / step + 1, rows = (map.rows() - 1) / step + 1;
  // Vertex and face records go straight into buffers of their final size (a full-resolution map
  // has ~1.1 M vertices and ~2.2 M faces: appending 4 bytes at a time cost more than the file write).
  std::vector<int> index(static_cast<std::size_t>(cols) * rows, -1);
  int vertex_count = 0;
  for (int j = 0; j < rows; ++j) {
    const float* h = map.height_mm.ptr<float>(j * step);
    for (int i = 0; i < cols; ++i) {
      if (std::isfinite(h[i * step])) index[static_cast<std::size_t>(j) * cols + i] = vertex_count++;
    }
  }
  constexpr std::size_t kVertexBytes = 4 * sizeof(float), kFaceBytes = 1 + 3 * sizeof(int32_t);
  std::unique_ptr<char[]> vertices(new char[static_cast<std::size_t>(vertex_count) * kVertexBytes]);
  char* v = vertices.get();
  for (int j = 0; j < rows; ++j) {
    const float* h = map.height_mm.ptr<float>(j * step);
    for (int i = 0; i < cols; ++i) {
      const float height = h[i * step];
      if (!std::isfinite(height)) continue;
      const cv::Vec3d X = map.ToLeftCamera(i * step, j * step, height);
      v = Put(v, static_cast<float>(X[0]));
      v = Put(v, static_cast<float>(X[1]));
      v = Put(v, static_cast<float>(X[2]));
      v = Put(v, height);
    }
  }
  const std::size_t max_faces = 2 * static_cast<std::size_t>(std::max(0, cols - 1)) * std::max(0, rows - 1);
  std::unique_ptr<char[]> faces(new char[std::max<std::size_t>(1, max_faces * kFaceBytes)]);
  char* f = faces.get();
  int face_count = 0;
  for (int j = 0; j + 1 < rows; ++j) {
    const int* top = index.data() + static_cast<std::size_t>(j) * cols;
    const int* bottom = top + cols;
    for (int i = 0; i + 1 < cols; ++i) {
      const int a = top[i], b = top[i + 1], c = bottom[i], d = bottom[i + 1];
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      // Counter-clockwise seen from the cameras (heights point towards them).
      for (const auto& tri : {std::array<int, 3>{a, c, b}, std::array<int, 3>{b, c, d}}) {
        f = Put(f, static_cast<uint8_t>(3));
        for (int vertex : tri) f = Put(f, static_cast<int32_t>(vertex));
        ++face_count;
      }
    }
  }
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment FabricQA height map, left camera frame, mm\n"
      "element vertex " + std::to_string(vertex_count) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty float quality\n"
      "element face " + std::to_string(face_count) +
      "\nproperty list uchar int vertex_indices\nend_header\n";
  WriteFileAtomically(path, {header, std::string_view(vertices.get(), static_cast<std::size_t>(v - vertices.get())),
                             std::string_view(faces.get(), static_cast<std::size_t>(f - faces.get()))});
}

}  // namespace fabricqa
