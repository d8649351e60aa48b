#include "ui/results/database_check.h"

#include <QCoreApplication>
#include <QMessageBox>
#include <QPushButton>

#include <unistd.h>

#include <filesystem>

#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/store/results_store.h"

namespace fabricqa::ui {
namespace fs = std::filesystem;

bool IsDatabaseWritable(const std::string& path) {
  std::error_code ec;
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0) return false;
  return !fs::exists(dir, ec) || ::access(dir.c_str(), W_OK) == 0;
}

DatabaseCheck CheckDatabase(const std::string& path, bool writable) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    if (!writable) {
      return {DatabaseCheck::State::kUnusable,
              "the results database '" + path + "' does not exist and its folder is not writable"};
    }
    return {DatabaseCheck::State::kCreate, {}};
  }
  try {
    // Read-only first: nothing of a damaged file is touched while it is examined.
    auto store = ResultsStore::Open(path, SqliteDb::Mode::kReadOnly);
    std::string problem;
    if (!store->CheckIntegrity(&problem)) {
      return {DatabaseCheck::State::kUnusable, "the results database '" + path + "' is damaged: " + problem};
    }
  } catch (const Error& e) {
    const std::string what = e.what();
    // An older schema cannot be read read-only but is upgraded when the file is writable.
    const bool older = what.find("older schema") != std::string::npos;
    if (!(older && writable)) return {DatabaseCheck::State::kUnusable, what};
  }
  if (!writable) {
    return {DatabaseCheck::State::kReadOnly,
            "the results database '" + path + "' is read-only for this user; results can be browsed, "
            "but nothing can be captured, re-graded or overridden until it is writable"};
  }
  return {DatabaseCheck::State::kOk, {}};
}

std::string MoveDatabaseAside(const std::string& path) {
  std::string stamp = UtcNowIso8601().substr(0, 19);
  for (char& c : stamp) {
    if (c == ':') c = '-';
  }
  std::string target = path + ".damaged-" + stamp;
  std::error_code ec;
  for (int n = 2; fs::exists(target, ec) || fs::exists(target + "-wal", ec); ++n) {
    target = path + ".damaged-" + stamp + "-" + std::to_string(n);
  }
  for (const char* suffix : {"", "-wal", "-shm"}) {
    const std::string from = path + suffix;
    if (!fs::exists(from, ec)) continue;
    fs::rename(from, target + suffix, ec);
    if (ec) {
      ThrowBadInput("cannot move the results database '" + from + "' aside to '" + target + suffix + "': " +
                    ec.message());
    }
  }
  FQA_LOG_WARNING << "results database " << path << " moved aside to " << target;
  return target;
}

StartupDatabase ResolveDatabaseAtStartup(const std::string& path, QWidget* parent) {
  StartupDatabase out;
  out.path = path;
  const DatabaseCheck check = CheckDatabase(path, IsDatabaseWritable(path));
  if (check.state == DatabaseCheck::State::kReadOnly) {
    out.read_only_reason = check.problem;
    FQA_LOG_WARNING << check.problem;
    QMessageBox::warning(parent, QCoreApplication::translate("DatabaseCheck", "Results database is read-only"),
                         QCoreApplication::translate("DatabaseCheck",
                                                     "%1.\n\nFabricQA opens it read-only: captures are disabled.")
                             .arg(QString::fromStdString(check.problem)));
    return out;
  }
  if (check.state == DatabaseCheck::State::kOk) {
    // Upgrade an older schema now: the history and results panels open the file read-only, which
    // cannot migrate it.
    try {
      ResultsStore::Open(path);
    } catch (const Error& e) {
      FQA_LOG_ERROR << "results database " << path << " cannot be upgraded: " << e.what();
    }
    return out;
  }
  if (check.state != DatabaseCheck::State::kUnusable) return out;
  FQA_LOG_ERROR << check.problem;
  QMessageBox box(QMessageBox::Critical,
                  QCoreApplication::translate("DatabaseCheck", "Results database cannot be used"),
                  QCoreApplication::translate("DatabaseCheck",
                                              "%1\n\nStart a new, empty database? The old file is renamed, "
                                              "not deleted or overwritten, so it can still be examined or "
                                              "recovered.")
                      .arg(QString::fromStdString(check.problem)),
                  QMessageBox::NoButton, parent);
  QPushButton* start_new =
      box.addButton(QCoreApplication::translate("DatabaseCheck", "Start a new database"), QMessageBox::AcceptRole);
  box.addButton(QCoreApplication::translate("DatabaseCheck", "Quit"), QMessageBox::RejectRole);
  box.exec();
  if (box.clickedButton() != start_new) {
    out.quit = true;
    return out;
  }
  try {
    const std::string aside = MoveDatabaseAside(path);
    QMessageBox::information(parent, QCoreApplication::translate("DatabaseCheck", "New results database"),
                             QCoreApplication::translate("DatabaseCheck",
                                                         "The old database was renamed to\n%1\nA new one is "
                                                         "created at\n%2")
                                 .arg(QString::fromStdString(aside), QString::fromStdString(path)));
  } catch (const Error& e) {
    QMessageBox::critical(parent, QCoreApplication::translate("DatabaseCheck", "Results database cannot be used"),
                          QString::fromUtf8(e.what()));
    out.quit = true;
  }
  return out;
}

}  // namespace fabricqa::ui
