#include "core/store/sqlite_db.h"

#include <sqlite3.h>

#include "core/common/error.h"
#include "core/common/log.h"

namespace fabricqa {

SqliteDb::SqliteDb(const std::string& path, Mode mode) : path_(path), mode_(mode) {
  const int flags = mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_FULLMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    ThrowBadInput("cannot open results database '" + path + "': " + message +
                  (mode == Mode::kReadWrite ? " (is the folder writable?)" : ""));
  }
  sqlite3_busy_timeout(db_, 5000);
  sqlite3_extended_result_codes(db_, 1);
}

SqliteDb::~SqliteDb() {
  if (db_) sqlite3_close_v2(db_);
}

void SqliteDb::Fail(const std::string& what, int code) const {
  const std::string detail = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(code);
  const int primary = code & 0xff;
  std::string advice;
  if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT) {
    advice = " - the file is not a FabricQA database or is damaged; open it read-only or start a new database";
  } else if (primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN || primary == SQLITE_PERM) {
    advice = " - the database is read-only here; open it read-only or choose a writable location";
  } else if (primary == SQLITE_FULL) {
    advice = " - the disk is full; free space and try again (nothing was written)";
  } else if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED) {
    advice = " - another program holds the database; close it and retry";
  }
  const ErrorKind kind = primary == SQLITE_CONSTRAINT ? ErrorKind::kBadInput
                         : (primary == SQLITE_MISUSE || primary == SQLITE_ERROR) ? ErrorKind::kInternal
                                                                                 : ErrorKind::kBadInput;
  throw Error(kind, "results database '" + path_ + "': " + what + ": " + detail + advice);
}

void SqliteDb::Execute(const std::string& sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  if (rc != SQLITE_OK) {
    const std::string text = message ? message : "";
    sqlite3_free(message);
    Fail("'" + sql.substr(0, 60) + "' failed (" + text + ")", rc);
  }
}

std::int64_t SqliteDb::LastInsertId() const { return sqlite3_last_insert_rowid(db_); }
int SqliteDb::Changes() const { return sqlite3_changes(db_); }

SqliteStatement::SqliteStatement(SqliteDb& db, const std::string& sql) : db_(db), sql_(sql) {
  const int rc = sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &statement_, nullptr);
  if (rc != SQLITE_OK) db_.Fail("cannot prepare '" + sql.substr(0, 60) + "'", rc);
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(statement_); }

SqliteStatement& SqliteStatement::Bind(int index, std::int64_t value) {
  sqlite3_bind_int64(statement_, index, value);
  return *this;
}
SqliteStatement& SqliteStatement::Bind(int index, double value) {
  sqlite3_bind_double(statement_, index, value);
  return *this;
}
SqliteStatement& SqliteStatement::Bind(int index, const std::string& value) {
  sqlite3_bind_text(statement_, index, value.c_str(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
  return *this;
}
SqliteStatement& SqliteStatement::BindNull(int index) {
  sqlite3_bind_null(statement_, index);
  return *this;
}
SqliteStatement& SqliteStatement::Bind(int index, const std::optional<double>& value) {
  return value ? Bind(index, *value) : BindNull(index);
}

bool SqliteStatement::Step() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.Fail("'" + sql_.substr(0, 60) + "' failed", rc);
}

void SqliteStatement::Run() {
  while (Step()) {
  }
}

void SqliteStatement::Reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

std::int64_t SqliteStatement::Int(int column) const { return sqlite3_column_int64(statement_, column); }
double SqliteStatement::Double(int column) const { return sqlite3_column_double(statement_, column); }
std::optional<double> SqliteStatement::OptionalDouble(int column) const {
  if (IsNull(column)) return std::nullopt;
  return Double(column);
}
std::string SqliteStatement::Text(int column) const {
  const unsigned char* text = sqlite3_column_text(statement_, column);
  return text ? reinterpret_cast<const char*>(text) : "";
}
bool SqliteStatement::IsNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

SqliteTransaction::SqliteTransaction(SqliteDb& db) : db_(db) { db_.Execute("BEGIN IMMEDIATE"); }

SqliteTransaction::~SqliteTransaction() {
  if (done_) return;
  try {
    db_.Execute("ROLLBACK");
  } catch (const std::exception& e) {
    FQA_LOG_ERROR << "rollback failed: " << e.what();
  }
}

void SqliteTransaction::Commit() {
  db_.Execute("COMMIT");
  done_ = true;
}

}  // namespace fabricqa
