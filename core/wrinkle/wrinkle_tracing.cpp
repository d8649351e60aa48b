#include "core/wrinkle/wrinkle_tracing.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

namespace fabricqa {
namespace {

// 4-neighbours first so that a walk does not cut a staircase corner and skip a pixel.
constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

// Ring order of the 8 neighbours, so that consecutive entries are 8-adjacent.
constexpr int kRingDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kRingDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Thinning leaves 4-connected staircases whose corner pixels have three neighbours, which
// would make every step of a diagonal wrinkle a junction. A pixel whose neighbours stay connected
// without it and that joins two perpendicular 4-neighbours is such a corner: remove it.
void RemoveStaircaseCorners(cv::Mat& skeleton) {
  for (int pass = 0; pass < 3; ++pass) {
    bool changed = false;
    for (int r = 1; r < skeleton.rows - 1; ++r) {
      for (int c = 1; c < skeleton.cols - 1; ++c) {
        if (!skeleton.at<unsigned char>(r, c)) continue;
        bool ring[8];
        int count = 0;
        for (int k = 0; k < 8; ++k) {
          ring[k] = skeleton.at<unsigned char>(r + kRingDy[k], c + kRingDx[k]) != 0;
          count += ring[k];
        }
        if (count < 2) continue;
        // Groups of set neighbours along the ring; a 4-neighbour also touches the 4-neighbours
        // two ring steps away (through the corner), a diagonal only its ring neighbours.
        int groups = 0;
        for (int k = 0; k < 8; ++k) {
          if (ring[k] && !ring[(k + 7) % 8]) {
            const bool four = k % 2 == 0;
            const bool joined_to_previous = four && ring[(k + 6) % 8];
            if (!joined_to_previous) ++groups;
          }
        }
        if (groups == 0) groups = 1;  // every neighbour set
        const bool perpendicular = (ring[0] && ring[2]) || (ring[2] && ring[4]) || (ring[4] && ring[6]) ||
                                   (ring[6] && ring[0]);
        if (groups == 1 && perpendicular) {
          skeleton.at<unsigned char>(r, c) = 0;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
}

}  // namespace

std::vector<std::vector<cv::Point>> TraceWrinkleChains(const cv::Mat& mask, int min_spur_px) {
  CV_Assert(mask.type() == CV_8UC1);
  // Pad by one pixel so the walk never needs bounds checks.
  cv::Mat binary = cv::Mat::zeros(mask.rows + 2, mask.cols + 2, CV_8U);
  binary(cv::Rect(1, 1, mask.cols, mask.rows)).setTo(255, mask != 0);
  // Guo-Hall, not Zhang-Suen: OpenCV's Zhang-Suen erases two-pixel-thick staircases running
  // down-right completely, which is what a wrinkle at 45 deg looks like in the wrinkle map.
  cv::Mat skeleton;
  cv::ximgproc::thinning(binary, skeleton, cv::ximgproc::THINNING_GUOHALL);

  RemoveStaircaseCorners(skeleton);

  cv::Mat degree = cv::Mat::zeros(skeleton.size(), CV_8U);
  std::vector<cv::Point> pixels;
  for (int r = 1; r < skeleton.rows - 1; ++r) {
    for (int c = 1; c < skeleton.cols - 1; ++c) {
      if (!skeleton.at<unsigned char>(r, c)) continue;
      int n = 0;
      for (int k = 0; k < 8; ++k) n += skeleton.at<unsigned char>(r + kDy[k], c + kDx[k]) ? 1 : 0;
      degree.at<unsigned char>(r, c) = static_cast<unsigned char>(n);
      pixels.emplace_back(c, r);
    }
  }
  auto on = [&](cv::Point p) { return skeleton.at<unsigned char>(p) != 0; };
  auto is_node = [&](cv::Point p) { return degree.at<unsigned char>(p) != 2; };
  cv::Mat visited = cv::Mat::zeros(skeleton.size(), CV_8U);

  std::vector<std::vector<cv::Point>> chains;
  auto walk = [&](cv::Point start, cv::Point first) {
    std::vector<cv::Point> chain{start, first};
    visited.at<unsigned char>(first) = 1;
    cv::Point cur = first;
    while (!is_node(cur)) {
      cv::Point next(-1, -1);
      for (int k = 0; k < 8 && next.x < 0; ++k) {
        const cv::Point q(cur.x + kDx[k], cur.y + kDy[k]);
        if (!on(q) || q == chain[chain.size() - 2]) continue;
        if (!is_node(q) && visited.at<unsigned char>(q)) continue;
        if (is_node(q) && q == start && chain.size() < 3) continue;
        next = q;
      }
      if (next.x < 0) break;
      chain.push_back(next);
      if (is_node(next)) break;
      visited.at<unsigned char>(next) = 1;
      cur = next;
    }
    return chain;
  };

  for (const cv::Point& p : pixels) {
    if (!is_node(p)) continue;
    const int deg = degree.at<unsigned char>(p);
    if (deg == 0) continue;  // an isolated pixel is no wrinkle
    for (int k = 0; k < 8; ++k) {
      const cv::Point q(p.x + kDx[k], p.y + kDy[k]);
      if (!on(q) || is_node(q) || visited.at<unsigned char>(q)) continue;
      std::vector<cv::Point> chain = walk(p, q);
      const bool touches_junction = deg >= 3 || degree.at<unsigned char>(chain.back()) >= 3;
      const bool free_end = deg == 1 || degree.at<unsigned char>(chain.back()) == 1;
      if (touches_junction && free_end && static_cast<int>(chain.size()) < min_spur_px) continue;
      chains.push_back(std::move(chain));
    }
  }
  // Closed loops: every pixel has degree 2, none was reached from a node.
  for (const cv::Point& p : pixels) {
    if (is_node(p) || visited.at<unsigned char>(p)) continue;
    visited.at<unsigned char>(p) = 1;
    cv::Point q(-1, -1);
    for (int k = 0; k < 8 && q.x < 0; ++k) {
      const cv::Point n(p.x + kDx[k], p.y + kDy[k]);
      if (on(n) && !visited.at<unsigned char>(n)) q = n;
    }
    if (q.x < 0) continue;
    std::vector<cv::Point> chain = walk(p, q);
    chain.push_back(p);
    chains.push_back(std::move(chain));
  }
  for (auto& chain : chains) {
    for (cv::Point& p : chain) p -= cv::Point(1, 1);  // undo the padding
  }
  return chains;
}

std::vector<std::vector<cv::Point>> LinkChains(std::vector<std::vector<cv::Point>> chains, double max_gap_px,
                                               double max_angle_deg, int direction_px) {
  if (max_gap_px <= 0 || chains.size() < 2) return chains;
  const double cos_max = std::cos(max_angle_deg * 3.14159265358979323846 / 180.0);
  struct End {
    int chain;
    bool at_back;
    cv::Point2d pos, out;  // outward unit direction
  };
  auto end_of = [&](int i, bool back) {
    const auto& ch = chains[i];
    const int n = static_cast<int>(ch.size());
    const int k = std::min(direction_px, n - 1);
    const cv::Point2d tip = back ? cv::Point2d(ch[n - 1]) : cv::Point2d(ch[0]);
    const cv::Point2d inner = back ? cv::Point2d(ch[n - 1 - k]) : cv::Point2d(ch[k]);
    cv::Point2d d = tip - inner;
    const double len = cv::norm(d);
    return End{i, back, tip, len > 0 ? d / len : cv::Point2d(0, 0)};
  };
  struct Pair {
    double cost;
    int a, b;  // indices into ends
  };
  // Joins repeat until no pair is left: each join makes a new chain whose ends are re-evaluated.
  for (int round = 0; round < 64; ++round) {
    std::vector<End> ends;
    for (int i = 0; i < static_cast<int>(chains.size()); ++i) {
      if (chains[i].size() < 2) continue;
      ends.push_back(end_of(i, false));
      ends.push_back(end_of(i, true));
    }
    std::vector<Pair> pairs;
    for (int i = 0; i < static_cast<int>(ends.size()); ++i) {
      for (int j = i + 1; j < static_cast<int>(ends.size()); ++j) {
        const End& ea = ends[i];
        const End& eb = ends[j];
        if (ea.chain == eb.chain) continue;
        const cv::Point2d gap = eb.pos - ea.pos;
        const double dist = cv::norm(gap);
        if (dist > max_gap_px) continue;
        const double straight = -ea.out.dot(eb.out);
        if (straight < cos_max) continue;
        // The gap must lie ahead of both ends, sideways by at most 3/4 of the largest gap: near
        // a crossing the crest of each wrinkle bends towards the other one, and the junction's
        // middle segment may have gone to the other wrinkle, so the ends are offset sideways.
        const double lateral_max = std::max(1.5, 0.75 * max_gap_px);
        if (ea.out.dot(gap) < -1.0 || -eb.out.dot(gap) < -1.0) continue;
        if (std::abs(ea.out.cross(gap)) > lateral_max || std::abs(eb.out.cross(gap)) > lateral_max) continue;
        pairs.push_back({(1.0 - straight) + 0.01 * dist, i, j});
      }
    }
    if (pairs.empty()) break;
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.cost < y.cost; });
    std::vector<unsigned char> used(chains.size(), 0);
    bool joined = false;
    for (const Pair& p : pairs) {
      const End& ea = ends[p.a];
      const End& eb = ends[p.b];
      if (used[ea.chain] || used[eb.chain]) continue;
      used[ea.chain] = used[eb.chain] = 1;
      std::vector<cv::Point> first = std::move(chains[ea.chain]);
      std::vector<cv::Point> second = std::move(chains[eb.chain]);
      if (!ea.at_back) std::reverse(first.begin(), first.end());
      if (eb.at_back) std::reverse(second.begin(), second.end());
      // Straight pixel line across the gap (none when the ends touch or coincide).
      const cv::Point from = first.back(), to = second.front();
      if (from != to) {
        cv::LineIterator it(from, to, 8);
        for (int k = 0; k < it.count; ++k, ++it) {
          const cv::Point q = it.pos();
          if (q != from && q != to) first.push_back(q);
        }
      }
      const auto start = from == to ? second.begin() + 1 : second.begin();
      first.insert(first.end(), start, second.end());
      chains[ea.chain] = std::move(first);
      chains[eb.chain].clear();
      joined = true;
    }
    chains.erase(std::remove_if(chains.begin(), chains.end(), [](const auto& c) { return c.empty(); }), chains.end());
    if (!joined) break;
  }
  return chains;
}

std::vector<cv::Point2d> SmoothChain(const std::vector<cv::Point>& chain, int half) {
  std::vector<cv::Point2d> out(chain.size());
  const int n = static_cast<int>(chain.size());
  for (int i = 0; i < n; ++i) {
    const int h = std::min({half, i, n - 1 - i});
    cv::Point2d sum(0, 0);
    for (int j = i - h; j <= i + h; ++j) sum += cv::Point2d(chain[j]);
    out[i] = sum / static_cast<double>(2 * h + 1);
  }
  return out;
}

double ChainLength(const std::vector<cv::Point2d>& points) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += cv::norm(points[i] - points[i - 1]);
  return length;
}

}  // namespace fabricqa
