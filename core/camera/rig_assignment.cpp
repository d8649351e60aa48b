#include "core/camera/rig_assignment.h"

#include <algorithm>
#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/common/paths.h"

namespace fabricqa {
namespace fs = std::filesystem;

std::string DefaultRigAssignmentPath() { return (fs::path(UserConfigDir()) / "rig.json").string(); }

std::vector<RigAssignment> ReadRigAssignments(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  const Json json = Json::ReadFile(path);
  std::vector<RigAssignment> rigs;
  try {
    for (const Json& rig : json.At("rigs").AsArray()) {
      RigAssignment a;
      a.left_key = rig.At("left").At("serial").AsString();
      a.right_key = rig.At("right").At("serial").AsString();
      a.left_model = rig.At("left").GetString("model", "");
      a.right_model = rig.At("right").GetString("model", "");
      rigs.push_back(a);
    }
  } catch (const Error& e) {
    ThrowBadInput("rig assignment '" + path + "' is not valid (" + e.what() +
                  "); delete it and the sides are assigned again");
  }
  return rigs;
}

void WriteRigAssignments(const std::string& path, const std::vector<RigAssignment>& rigs) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  Json list = Json::MakeArray();
  for (const auto& a : rigs) {
    Json rig = Json::MakeObject();
    rig["left"] = Json::MakeObject();
    rig["left"]["serial"] = a.left_key;
    rig["left"]["model"] = a.left_model;
    rig["right"] = Json::MakeObject();
    rig["right"]["serial"] = a.right_key;
    rig["right"]["model"] = a.right_model;
    list.PushBack(rig);
  }
  Json json = Json::MakeObject();
  json["format"] = "fabricqa-rig-assignment";
  json["version"] = 1;
  json["rigs"] = list;
  WriteFileAtomically(path, json.Dump(2) + "\n");
}

const RigAssignment* FindRigAssignment(const std::vector<RigAssignment>& rigs, const std::string& a,
                                       const std::string& b) {
  for (const auto& rig : rigs) {
    if (rig.left_key == a || rig.right_key == a || rig.left_key == b || rig.right_key == b) return &rig;
  }
  return nullptr;
}

bool AssignLeft(const std::vector<RigAssignment>& rigs, const std::string& a, const std::string& b) {
  if (const RigAssignment* stored = FindRigAssignment(rigs, a, b)) {
    if (stored->left_key == a || stored->right_key == b) return true;
    if (stored->left_key == b || stored->right_key == a) return false;
  }
  return a < b;
}

void RememberRigAssignment(std::vector<RigAssignment>* rigs, const RigAssignment& rig) {
  std::erase_if(*rigs, [&](const RigAssignment& r) {
    return r.left_key == rig.left_key || r.right_key == rig.left_key || r.left_key == rig.right_key ||
           r.right_key == rig.right_key;
  });
  rigs->push_back(rig);
}

}  // namespace fabricqa
