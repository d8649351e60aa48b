#pragma once
// Which camera is left and which is right, by serial number (CameraIdentity::Key), kept in a
// small JSON file in the user's config folder so the rig keeps its sides however the cables are
// plugged in.
#include <string>

namespace fabricqa {

struct RigAssignment {
  std::string left_key, right_key;
  std::string left_model, right_model;  // for the operator reading the file
  bool empty() const { return left_key.empty() && right_key.empty(); }
};

std::string DefaultRigAssignmentPath();  // UserConfigDir()/rig.json

// A missing file is an empty assignment; a corrupt one throws Error(kBadInput) naming it.
RigAssignment ReadRigAssignment(const std::string& path);
// Atomically, creating the folder if needed.
void WriteRigAssignment(const std::string& path, const RigAssignment& assignment);

// Which of two keys goes left: the stored sides if either key is known (a replaced camera takes
// the side its partner leaves free), else the smaller key (the operator swaps if wrong).
// Returns true if `a` is left.
bool AssignLeft(const RigAssignment& stored, const std::string& a, const std::string& b);

}  // namespace fabricqa
