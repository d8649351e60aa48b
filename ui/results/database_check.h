#pragma once
// What the GUI does with the results database at startup. A read-only file is opened read-only
// (browsing works, captures are disabled with the reason); a damaged or foreign file is never
// written: the operator chooses to start a new database (the old file renamed aside, never
// overwritten or deleted) or to quit. The decision is a plain function so it is tested without
// dialogs; ResolveDatabaseAtStartup() asks the questions.
#include <QString>

#include <string>

class QWidget;

namespace fabricqa::ui {

struct DatabaseCheck {
  enum class State { kCreate, kOk, kReadOnly, kUnusable };
  State state = State::kOk;
  std::string problem;  // for kReadOnly and kUnusable: what is wrong, naming the file
};

// `writable`: whether this process may write the file and its folder (WAL needs both);
// IsDatabaseWritable() answers it for real files.
DatabaseCheck CheckDatabase(const std::string& path, bool writable);
bool IsDatabaseWritable(const std::string& path);

// Renames `path` (and its -wal / -shm files) to "<path>.damaged-<UTC time>[-N]", a name not in use,
// and returns the new name of the database file. Throws Error when the rename fails.
std::string MoveDatabaseAside(const std::string& path);

struct StartupDatabase {
  std::string path;
  std::string read_only_reason;  // non-empty: open read-only
  bool quit = false;
};
// The checks and, when needed, the questions (message boxes on `parent`).
StartupDatabase ResolveDatabaseAtStartup(const std::string& path, QWidget* parent);

}  // namespace fabricqa::ui
