#include "core/camera/folder_pairs.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace fs = std::filesystem;
namespace {

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

bool IsSeparator(char c) { return c == '_' || c == '-' || c == '.' || c == ' '; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

const std::set<std::string>& DecodableExtensions() {
  static const std::set<std::string> e = {".jpg", ".jpeg", ".png", ".tif", ".tiff", ".bmp", ".ppm", ".pgm"};
  return e;
}
const std::set<std::string>& RawExtensions() {
  static const std::set<std::string> e = {".cr2", ".cr3", ".nef", ".arw", ".dng", ".orf", ".raf", ".rw2"};
  return e;
}

// Strips a leading separator run from what remains after removing the side token.
std::string TrimSeparators(std::string key) {
  while (!key.empty() && IsSeparator(key.front())) key.erase(key.begin());
  while (!key.empty() && IsSeparator(key.back())) key.pop_back();
  return key;
}

bool MatchPrefix(const std::string& stem, const std::string& token, std::string* rest) {
  if (stem.size() < token.size() || stem.compare(0, token.size(), token) != 0) return false;
  if (stem.size() == token.size()) {
    *rest = "";
    return true;
  }
  const char next = stem[token.size()];
  if (!IsSeparator(next) && !IsDigit(next)) return false;
  *rest = TrimSeparators(stem.substr(token.size()));
  return true;
}

bool MatchSuffix(const std::string& stem, const std::string& token, bool digit_allowed,
                 std::string* rest) {
  if (stem.size() <= token.size()) return false;
  if (stem.compare(stem.size() - token.size(), token.size(), token) != 0) return false;
  const char before = stem[stem.size() - token.size() - 1];
  if (!IsSeparator(before) && !(digit_allowed && IsDigit(before))) return false;
  *rest = TrimSeparators(stem.substr(0, stem.size() - token.size()));
  return true;
}

// Empty if the bytes look complete for their format; else why not.
std::string TruncationReason(const std::string& bytes, const std::string& extension) {
  if (extension == ".jpg" || extension == ".jpeg") {
    std::size_t end = bytes.size();
    while (end > 0 && (bytes[end - 1] == '\0')) --end;  // some writers pad after the end marker
    if (end < 2 || static_cast<unsigned char>(bytes[end - 2]) != 0xFF ||
        static_cast<unsigned char>(bytes[end - 1]) != 0xD9) {
      return "truncated: the JPEG end marker is missing (an incomplete copy?)";
    }
  } else if (extension == ".png") {
    static const std::string iend("IEND\xAE\x42\x60\x82", 8);
    if (bytes.size() < iend.size() || bytes.compare(bytes.size() - iend.size(), iend.size(), iend) != 0) {
      return "truncated: the PNG end chunk is missing (an incomplete copy?)";
    }
  }
  return {};
}

struct Candidate {
  std::string path;
  std::string extension;
  bool is_left = false;
  std::string key;
  std::string reason;  // set when rejected
  int width = 0, height = 0;
};

void Validate(Candidate& c) {
  if (RawExtensions().count(c.extension)) {
    c.reason = "camera raw files cannot be decoded by FabricQA; export the pair as TIFF or JPEG";
    return;
  }
  std::string bytes;
  try {
    bytes = ReadFileBytes(c.path);
  } catch (const Error& e) {
    c.reason = "cannot be read";
    return;
  }
  if (bytes.empty()) {
    c.reason = "empty file";
    return;
  }
  if (std::string why = TruncationReason(bytes, c.extension); !why.empty()) {
    c.reason = why;
    return;
  }
  cv::Mat image;
  try {
    image = cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) {
    c.reason = "cannot be decoded as an image (corrupt, or not the format its extension says)";
    return;
  }
  c.width = image.cols;
  c.height = image.rows;
}

}  // namespace

bool ParsePairName(const std::string& file_name, bool* is_left, std::string* key) {
  const std::string stem = Lower(fs::path(file_name).stem().string());
  struct Rule {
    bool prefix;
    std::string left, right;
    bool digit_allowed;
  };
  static const Rule rules[] = {
      {true, "left", "right", true},
      {false, "left", "right", false},
      {true, "l", "r", true},
      {false, "l", "r", true},
  };
  for (const auto& rule : rules) {
    for (const bool left : {true, false}) {
      const std::string& token = left ? rule.left : rule.right;
      std::string rest;
      const bool match = rule.prefix ? MatchPrefix(stem, token, &rest)
                                     : MatchSuffix(stem, token, rule.digit_allowed, &rest);
      if (match) {
        *is_left = left;
        *key = rest;
        return true;
      }
    }
  }
  return false;
}

FolderScan ScanFolderPairs(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    ThrowBadInput("image folder '" + folder + "' does not exist or is not a folder");
  }
  FolderScan scan;
  scan.folder = folder;
  std::vector<Candidate> candidates;
  fs::directory_iterator it(folder, ec);
  if (ec) ThrowBadInput("cannot list image folder '" + folder + "': " + ec.message());
  for (const auto& entry : it) {
    if (!entry.is_regular_file(ec)) continue;
    Candidate c;
    c.path = entry.path().string();
    c.extension = Lower(entry.path().extension().string());
    if (!DecodableExtensions().count(c.extension) && !RawExtensions().count(c.extension)) continue;
    if (!ParsePairName(entry.path().filename().string(), &c.is_left, &c.key)) {
      c.reason = "its name says neither left nor right (expected left_*, *_left, L*, *_L, ... "
                 "with the same rest for both images of a pair)";
    }
    candidates.push_back(std::move(c));
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.path < b.path; });

  // Pair by key; a key taken twice on one side is ambiguous for every image claiming it.
  std::map<std::string, std::vector<Candidate*>> lefts, rights;
  for (auto& c : candidates) {
    if (c.reason.empty()) (c.is_left ? lefts : rights)[c.key].push_back(&c);
  }
  const auto mark_ambiguous = [](std::map<std::string, std::vector<Candidate*>>& side, const char* name) {
    for (auto& [key, list] : side) {
      if (list.size() < 2) continue;
      std::string names;
      for (auto* c : list) names += (names.empty() ? "" : ", ") + fs::path(c->path).filename().string();
      for (auto* c : list) {
        c->reason = std::string("ambiguous: several ") + name + " images have the pair key '" + key +
                    "' (" + names + ")";
      }
    }
  };
  mark_ambiguous(lefts, "left");
  mark_ambiguous(rights, "right");

  std::vector<Candidate*> to_validate;
  for (auto& c : candidates) {
    if (c.reason.empty()) to_validate.push_back(&c);
  }
  // Plain threads rather than cv::parallel_for_: OpenCV's pool is invisible to ThreadSanitizer,
  // and the camera layer is kept TSan-clean. Each image is decoded by exactly one thread.
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < to_validate.size(); i = next++) Validate(*to_validate[i]);
  };
  const unsigned helpers = std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()) - 1,
                                                 to_validate.size() > 1 ? to_validate.size() - 1 : 0);
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < helpers; ++t) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();

  for (auto& [key, left_list] : lefts) {
    Candidate* left = left_list.size() == 1 ? left_list[0] : nullptr;
    const auto r = rights.find(key);
    Candidate* right = r != rights.end() && r->second.size() == 1 ? r->second[0] : nullptr;
    if (!left || !left->reason.empty()) {
      if (right && right->reason.empty()) {
        right->reason = left ? "its left image " + fs::path(left->path).filename().string() +
                                   " was rejected (" + left->reason + ")"
                             : "its left image is ambiguous";
      }
      continue;
    }
    if (!right) {
      left->reason = "no right image with the pair key '" + key + "'";
      continue;
    }
    if (!right->reason.empty()) {
      left->reason = "its right image " + fs::path(right->path).filename().string() +
                     " was rejected (" + right->reason + ")";
      continue;
    }
    if (left->width != right->width || left->height != right->height) {
      const std::string sizes = std::to_string(left->width) + "x" + std::to_string(left->height) +
                                " vs " + std::to_string(right->width) + "x" + std::to_string(right->height);
      left->reason = "left and right images differ in size (" + sizes + ")";
      right->reason = left->reason;
      continue;
    }
    scan.pairs.push_back({key, left->path, right->path, left->width, left->height});
  }
  for (auto& [key, right_list] : rights) {
    if (right_list.size() == 1 && right_list[0]->reason.empty() && !lefts.count(key)) {
      right_list[0]->reason = "no left image with the pair key '" + key + "'";
    }
  }
  for (const auto& c : candidates) {
    if (!c.reason.empty()) scan.rejected.push_back({c.path, c.reason});
  }
  return scan;
}

}  // namespace fabricqa
