#include "core/stereo/contrast_normalize.h"

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "core/stereo/hot_loop.h"
#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

FQA_HOT_LOOP void Detail(const float* __restrict g, const float* __restrict box_sum, int w,
                         float norm, float* __restrict detail, float* __restrict energy) {
  for (int x = 0; x < w; ++x) {
    const float d = g[x] - box_sum[x] * norm;
    detail[x] = d;
    energy[x] = d * d;
  }
}

FQA_HOT_LOOP void Normalize(const float* __restrict detail, const float* __restrict energy_sum,
                            int w, float norm, float floor2, float gain, float* __restrict out) {
  for (int x = 0; x < w; ++x) out[x] = detail[x] * (gain / std::sqrt(energy_sum[x] * norm + floor2));
}

}  // namespace

cv::Mat NormalizeLocalContrast(const cv::Mat& grey, int window_px, double floor_grey,
                               cv::Mat* energy_out) {
  CV_Assert(grey.type() == CV_32F && window_px >= 1 && window_px % 2 == 1);
  constexpr float kGain = 20.0f;
  const int w = grey.cols, h = grey.rows, r = window_px / 2, k = window_px;
  const float norm = 1.0f / static_cast<float>(k * k);
  const float floor2 = static_cast<float>(floor_grey * floor_grey);
  cv::Mat out(grey.size(), CV_32F);
  if (energy_out) energy_out->create(grey.size(), CV_32F);
  // One streaming pass per stripe of rows: row sums of the grey image, then the detail row (grey
  // minus the box mean) and the row sums of its square, each in a small ring of rows, so nothing
  // image-sized is made besides the output (two box filters and their temporaries cost 4x the
  // CPU on 10 Mpx, most of it first touches of fresh memory).
  ParallelRows(h, [&](int y0, int y1) {
    const int slots = 2 * k + 1;
    std::vector<float> grey_sums(static_cast<size_t>(slots) * w), details(static_cast<size_t>(slots) * w),
        energy_sums(static_cast<size_t>(slots) * w), energy(w), box(w), pad(w + 2 * r);
    std::vector<int> grey_row(slots, -1), detail_row(slots, -1);
    std::vector<const float*> rows(k), e_rows(k);
    auto grey_sum = [&](int j) -> const float* {
      float* dst = grey_sums.data() + static_cast<size_t>(j % slots) * w;
      if (grey_row[j % slots] != j) {
        RowBoxSum(grey.ptr<float>(j), w, r, pad.data(), dst);
        grey_row[j % slots] = j;
      }
      return dst;
    };
    // The detail row j and the row sums of its square (index j % slots in both rings).
    auto detail = [&](int j) -> int {
      const int slot = j % slots;
      if (detail_row[slot] != j) {
        for (int t = 0; t < k; ++t) rows[t] = grey_sum(Reflect101(j - r + t, h));
        float* d = details.data() + static_cast<size_t>(slot) * w;
        SumRows(rows.data(), k, 0, w, box.data());
        Detail(grey.ptr<float>(j), box.data(), w, norm, d, energy.data());
        RowBoxSum(energy.data(), w, r, pad.data(), energy_sums.data() + static_cast<size_t>(slot) * w);
        detail_row[slot] = j;
      }
      return slot;
    };
    for (int y = y0; y < y1; ++y) {
      int centre = -1;
      for (int t = 0; t < k; ++t) {
        const int j = Reflect101(y - r + t, h);
        const int slot = detail(j);
        e_rows[t] = energy_sums.data() + static_cast<size_t>(slot) * w;
        if (j == y) centre = slot;
      }
      SumRows(e_rows.data(), k, 0, w, box.data());
      if (energy_out) {
        float* e = energy_out->ptr<float>(y);
        for (int x = 0; x < w; ++x) e[x] = box[x] * norm;
      }
      Normalize(details.data() + static_cast<size_t>(centre) * w, box.data(), w, norm, floor2,
                kGain, out.ptr<float>(y));
    }
  });
  return out;
}

}  // namespace fabricqa::stereo
