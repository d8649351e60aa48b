#pragma once
// The results database: specimens, tests, captures (paths + SHA-256), calibrations, measurements,
// grades, overrides (the audit log) and models. SQLite in WAL mode with foreign keys on; every
// multi-row write is one transaction, so a crash (even kill -9) leaves the last complete
// measurement in place and nothing half-written.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/store/records.h"
#include "core/store/sqlite_db.h"

namespace fabricqa {

class ResultsStore {
 public:
  static constexpr int kSchemaVersion = 2;

  // Opens (creating and migrating in read-write mode). A file that is not a FabricQA database or
  // is damaged -> Error(kBadInput) saying so; it is never overwritten. A newer schema than this
  // program knows -> Error(kBadInput) asking for a newer FabricQA.
  static std::unique_ptr<ResultsStore> Open(const std::string& path,
                                            SqliteDb::Mode mode = SqliteDb::Mode::kReadWrite);
  static std::string DefaultPath();  // UserDataDir()/results.sqlite

  int schema_version();
  bool read_only() const { return db_.read_only(); }
  const std::string& path() const { return db_.path(); }

  // Specimen codes are unique: a second AddSpecimen with the same code -> Error(kBadInput)
  // "specimen ID already used".
  std::int64_t AddSpecimen(SpecimenRecord specimen);
  std::optional<SpecimenRecord> FindSpecimen(const std::string& code);
  std::optional<SpecimenRecord> GetSpecimen(std::int64_t id);

  void AddCalibration(const CalibrationRecord& calibration);  // idempotent on id
  std::optional<CalibrationRecord> GetCalibration(const std::string& id);

  std::int64_t AddCapture(CaptureRecord capture);
  std::optional<CaptureRecord> GetCapture(std::int64_t id);
  // Measurement + its features + its grades in one transaction.
  std::int64_t AddMeasurement(MeasurementRecord measurement);
  // A new grading of an already stored capture (e.g. with the current model): a new measurement
  // attached to the capture, naming the one it re-graded (the capture's newest until now). The old
  // measurement, its grades and overrides stay. Error(kBadInput) when the capture does not exist.
  std::int64_t AddRegrade(MeasurementRecord measurement);
  // The audit log: reason and who are required. Returns the override id.
  std::int64_t OverrideGrade(std::int64_t grade_id, double new_value, const std::string& who,
                             const std::string& reason);

  std::int64_t AddTest(TestRecord test);
  std::optional<TestRecord> GetTest(const std::string& code);
  // Appends a specimen to a test (its next position). A test holds kSpecimensPerTest specimens;
  // a further one, a specimen already in the test or an unknown test -> Error(kBadInput).
  void AddSpecimenToTest(const std::string& test_code, std::int64_t specimen_id);
  std::optional<TestRecord> TestOfSpecimen(std::int64_t specimen_id);

  void AddModel(const ModelRecord& model);  // activating one deactivates others of its kind
  std::optional<ModelRecord> ActiveModel(const std::string& kind);

  // The matching rows with their grades, features and overrides, oldest first (with test_code: in
  // the test's specimen order, each specimen's oldest first). A constant number of statements
  // however many rows match (details are read in batches, not per row).
  std::vector<ResultRow> Query(const ResultQuery& query);
  std::vector<MeasurementRecord> MeasurementsOfCapture(std::int64_t capture_id);

  // PRAGMA integrity_check == "ok" and foreign_key_check empty.
  bool CheckIntegrity(std::string* problem = nullptr);

 private:
  explicit ResultsStore(const std::string& path, SqliteDb::Mode mode);
  void Migrate();
  void RequireWritable(const char* what);
  std::int64_t InsertMeasurement(const MeasurementRecord& measurement);  // inside a transaction
  // Fills grades and features of every measurement in `measurements` (and the overrides of their
  // grades into `overrides` by measurement id) with one statement per table and batch of ids.
  void LoadDetails(std::vector<MeasurementRecord*>& measurements,
                   std::map<std::int64_t, std::vector<OverrideRecord>>* overrides);

  SqliteDb db_;
};

}  // namespace fabricqa
