#pragma once
// Finding stereo pairs in a folder of images (lab archives, other rigs, our own sessions).
//
// Pairing rules, tried in this order on each file's name without extension, case-insensitive;
// the rest of the name is the pair key, and a left and a right image with the same key form a
// pair:
//   1. "left" / "right" as a prefix, followed by a separator (_ - . space) or a digit:
//      left_001.jpg + right_001.jpg, Left-3.png + Right-3.png, left.tif + right.tif
//   2. "left" / "right" as a suffix, after a separator: 001_left.jpg + 001_right.jpg
//      (FabricQA's own sessions: pair_0001_left.jpg + pair_0001_right.jpg)
//   3. "L" / "R" as a prefix, followed by a separator or a digit: L001.jpg + R001.jpg, L_3 + R_3
//   4. "L" / "R" as a suffix, after a separator or a digit: 001_L.jpg + 001_R.jpg, IMG7L + IMG7R
// Image files are .jpg .jpeg .png .tif .tiff .bmp .ppm .pgm and the camera raw formats
// (.cr2 .cr3 .nef .arw .dng .orf .raf .rw2), which are listed but rejected (no raw decoder);
// other files (sidecars, calibration) are ignored.
//
// Every image that does not end up in a pair is rejected with its reason: its name says neither
// left nor right; it has no partner; its key is taken twice on one side; it is empty, truncated
// (no JPEG end marker / PNG IEND chunk), or cannot be decoded; its partner was rejected; the two
// images of a pair differ in size.
#include <string>
#include <vector>

namespace fabricqa {

struct FolderImagePair {
  std::string key;  // the name with the side removed, lower case ("001", "" for left/right)
  std::string left_path;
  std::string right_path;
  int width = 0, height = 0;
};

struct RejectedImage {
  std::string path;
  std::string reason;
};

struct FolderScan {
  std::string folder;
  std::vector<FolderImagePair> pairs;  // sorted by key
  std::vector<RejectedImage> rejected;  // sorted by path
};

// Throws Error(kBadInput) if `folder` is not a readable folder. Decodes every image once
// (in parallel) to reject corrupt ones.
FolderScan ScanFolderPairs(const std::string& folder);

// Which side a file name means, and its pair key; false if the name says neither.
bool ParsePairName(const std::string& file_name, bool* is_left, std::string* key);

}  // namespace fabricqa
