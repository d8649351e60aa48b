#include "core/camera/rig_assignment.h"

#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/common/paths.h"

namespace fabricqa {
namespace fs = std::filesystem;

std::string DefaultRigAssignmentPath() { return (fs::path(UserConfigDir()) / "rig.json").string(); }

RigAssignment ReadRigAssignment(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  const Json json = Json::ReadFile(path);
  RigAssignment a;
  try {
    a.left_key = json.At("left").At("serial").AsString();
    a.right_key = json.At("right").At("serial").AsString();
    a.left_model = json.At("left").GetString("model", "");
    a.right_model = json.At("right").GetString("model", "");
  } catch (const Error& e) {
    ThrowBadInput("rig assignment '" + path + "' is not valid (" + e.what() +
                  "); delete it and the sides are assigned again");
  }
  return a;
}

void WriteRigAssignment(const std::string& path, const RigAssignment& a) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  Json json = Json::MakeObject();
  json["format"] = "fabricqa-rig-assignment";
  json["version"] = 1;
  json["left"] = Json::MakeObject();
  json["left"]["serial"] = a.left_key;
  json["left"]["model"] = a.left_model;
  json["right"] = Json::MakeObject();
  json["right"]["serial"] = a.right_key;
  json["right"]["model"] = a.right_model;
  WriteFileAtomically(path, json.Dump(2) + "\n");
}

bool AssignLeft(const RigAssignment& stored, const std::string& a, const std::string& b) {
  if (stored.left_key == a || stored.right_key == b) return true;
  if (stored.left_key == b || stored.right_key == a) return false;
  return a < b;
}

}  // namespace fabricqa
