#pragma once
// A thin RAII layer over SQLite: a connection, prepared statements with typed binding, and a
// transaction guard that rolls back unless committed. Every SQLite error becomes an Error that
// names the database file and the statement.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace fabricqa {

class SqliteDb;

class SqliteStatement {
 public:
  SqliteStatement(SqliteDb& db, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  SqliteStatement& Bind(int index, std::int64_t value);
  SqliteStatement& Bind(int index, double value);
  SqliteStatement& Bind(int index, const std::string& value);
  SqliteStatement& BindNull(int index);
  SqliteStatement& Bind(int index, const std::optional<double>& value);

  bool Step();  // true while a row is available
  void Run();   // steps a statement that returns no rows
  void Reset();

  std::int64_t Int(int column) const;
  double Double(int column) const;
  std::optional<double> OptionalDouble(int column) const;
  std::string Text(int column) const;
  bool IsNull(int column) const;

 private:
  SqliteDb& db_;
  sqlite3_stmt* statement_ = nullptr;
  std::string sql_;
};

class SqliteDb {
 public:
  enum class Mode { kReadWrite, kReadOnly };
  SqliteDb(const std::string& path, Mode mode);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  void Execute(const std::string& sql);  // one or more statements, no results
  std::int64_t LastInsertId() const;
  int Changes() const;
  const std::string& path() const { return path_; }
  bool read_only() const { return mode_ == Mode::kReadOnly; }
  sqlite3* handle() { return db_; }
  [[noreturn]] void Fail(const std::string& what, int code) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
  Mode mode_;
};

class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteDb& db);  // BEGIN IMMEDIATE: take the write lock up front
  ~SqliteTransaction();                      // rolls back if Commit() was not reached
  void Commit();

 private:
  SqliteDb& db_;
  bool done_ = false;
};

}  // namespace fabricqa
