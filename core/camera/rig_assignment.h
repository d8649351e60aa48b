#pragma once
// Which camera is left and which is right, by serial number (CameraIdentity::Key), kept in a
// small JSON file in the user's config folder so the rig keeps its sides however the cables are
// plugged in. The file remembers every rig it has seen (the lab's tethered pair, a folder
// replay, the simulated rig), so using one never forgets the sides of another.
#include <string>
#include <vector>

namespace fabricqa {

struct RigAssignment {
  std::string left_key, right_key;
  std::string left_model, right_model;  // for the operator reading the file
};

std::string DefaultRigAssignmentPath();  // UserConfigDir()/rig.json

// A missing file is an empty list; a corrupt one throws Error(kBadInput) naming it.
std::vector<RigAssignment> ReadRigAssignments(const std::string& path);
// Atomically, creating the folder if needed.
void WriteRigAssignments(const std::string& path, const std::vector<RigAssignment>& rigs);

// The remembered rig that contains `a` or `b`, or nullptr.
const RigAssignment* FindRigAssignment(const std::vector<RigAssignment>& rigs, const std::string& a,
                                       const std::string& b);
// Which of two keys goes left: the remembered sides if either key is known (a replaced camera
// takes the side its partner leaves free), else the smaller key (the operator swaps if wrong).
// Returns true if `a` is left.
bool AssignLeft(const std::vector<RigAssignment>& rigs, const std::string& a, const std::string& b);
// Replaces whatever was remembered about either camera of `rig` by `rig`.
void RememberRigAssignment(std::vector<RigAssignment>* rigs, const RigAssignment& rig);

}  // namespace fabricqa
