#include "core/store/results_store.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/paths.h"
#include "core/store/schema.h"

namespace fabricqa {

double ResultRow::EffectiveGrade(const std::string& standard) const {
  for (const GradeRecord& g : measurement.grades) {
    if (g.standard != standard) continue;
    double value = g.value;
    for (const OverrideRecord& o : overrides) {
      if (o.grade_id == g.id) value = o.new_value;
    }
    return value;
  }
  return std::nan("");
}

std::string ResultsStore::DefaultPath() {
  return (std::filesystem::path(UserDataDir()) / "results.sqlite").string();
}

ResultsStore::ResultsStore(const std::string& path, SqliteDb::Mode mode) : db_(path, mode) {}

std::unique_ptr<ResultsStore> ResultsStore::Open(const std::string& path, SqliteDb::Mode mode) {
  if (mode == SqliteDb::Mode::kReadWrite) {
    std::error_code ec;
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  } else if (!std::filesystem::exists(path)) {
    ThrowBadInput("results database '" + path + "' does not exist");
  }
  std::unique_ptr<ResultsStore> store(new ResultsStore(path, mode));
  // Reading the schema is the first touch of the file: a non-database fails here, before any
  // write could damage it.
  const int version = store->schema_version();
  if (version > kSchemaVersion) {
    ThrowBadInput("results database '" + path + "' has schema version " + std::to_string(version) +
                  ", newer than this FabricQA understands (" + std::to_string(kSchemaVersion) +
                  "); update FabricQA or open a copy read-only");
  }
  store->db_.Execute("PRAGMA foreign_keys = ON");
  if (mode == SqliteDb::Mode::kReadWrite) {
    store->db_.Execute("PRAGMA journal_mode = WAL");
    // FULL: a committed measurement survives a power cut, not only a crashed process.
    store->db_.Execute("PRAGMA synchronous = FULL");
    store->Migrate();
  } else if (version < kSchemaVersion) {
    ThrowBadInput("results database '" + path + "' has an older schema (" + std::to_string(version) +
                  ") and is opened read-only, so it cannot be upgraded; open it writable once");
  }
  return store;
}

int ResultsStore::schema_version() {
  SqliteStatement has(db_, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name='schema_version'");
  has.Step();
  if (has.Int(0) == 0) {
    SqliteStatement any(db_, "SELECT count(*) FROM sqlite_master");
    any.Step();
    if (any.Int(0) > 0) {
      ThrowBadInput("'" + db_.path() + "' is an SQLite database but not a FabricQA results database; "
                    "choose another file (it was not changed)");
    }
    return 0;
  }
  SqliteStatement v(db_, "SELECT max(version) FROM schema_version");
  return v.Step() && !v.IsNull(0) ? static_cast<int>(v.Int(0)) : 0;
}

void ResultsStore::Migrate() {
  const int current = schema_version();
  for (int next = current; next < kSchemaVersion; ++next) {
    SqliteTransaction tx(db_);
    if (next == 0) db_.Execute("CREATE TABLE schema_version (version INTEGER NOT NULL, applied_utc TEXT NOT NULL)");
    db_.Execute(kMigrations[static_cast<std::size_t>(next)]);
    SqliteStatement mark(db_, "INSERT INTO schema_version (version, applied_utc) VALUES (?, ?)");
    mark.Bind(1, static_cast<std::int64_t>(next + 1)).Bind(2, UtcNowIso8601()).Run();
    tx.Commit();
  }
}

void ResultsStore::RequireWritable(const char* what) {
  if (db_.read_only()) {
    ThrowBadInput(std::string("cannot ") + what + ": results database '" + db_.path() + "' is open read-only");
  }
}

std::int64_t ResultsStore::AddSpecimen(SpecimenRecord s) {
  RequireWritable("add a specimen");
  if (s.code.empty()) ThrowBadInput("a specimen needs an ID");
  if (FindSpecimen(s.code)) {
    ThrowBadInput("specimen ID '" + s.code + "' is already used; give this specimen another ID "
                  "(or open the existing record to re-grade it)");
  }
  if (s.created_utc.empty()) s.created_utc = UtcNowIso8601();
  SqliteStatement st(db_,
                     "INSERT INTO specimens (code, lot, description, fibre_content, construction, colour, "
                     "test_method, cycles, operator_name, created_utc) VALUES (?,?,?,?,?,?,?,?,?,?)");
  st.Bind(1, s.code).Bind(2, s.lot).Bind(3, s.description).Bind(4, s.fibre_content).Bind(5, s.construction);
  st.Bind(6, s.colour).Bind(7, s.test_method).Bind(8, s.cycles).Bind(9, s.operator_name).Bind(10, s.created_utc);
  st.Run();
  return db_.LastInsertId();
}

namespace {

constexpr const char* kSpecimenColumns =
    "id, code, lot, description, fibre_content, construction, colour, test_method, cycles, operator_name, created_utc";

SpecimenRecord ReadSpecimen(const SqliteStatement& st, int base = 0) {
  SpecimenRecord s;
  s.id = st.Int(base + 0);
  s.code = st.Text(base + 1);
  s.lot = st.Text(base + 2);
  s.description = st.Text(base + 3);
  s.fibre_content = st.Text(base + 4);
  s.construction = st.Text(base + 5);
  s.colour = st.Text(base + 6);
  s.test_method = st.Text(base + 7);
  s.cycles = st.Text(base + 8);
  s.operator_name = st.Text(base + 9);
  s.created_utc = st.Text(base + 10);
  return s;
}

constexpr const char* kCaptureColumns =
    "c.id, c.specimen_id, c.captured_utc, c.left_path, c.right_path, c.left_sha256, c.right_sha256, "
    "coalesce(c.calibration_id, ''), c.sidecar_json, c.complete, c.study";
constexpr int kCaptureColumnCount = 11;

CaptureRecord ReadCapture(const SqliteStatement& st, int base) {
  CaptureRecord c;
  c.id = st.Int(base + 0);
  c.specimen_id = st.Int(base + 1);
  c.captured_utc = st.Text(base + 2);
  c.left_path = st.Text(base + 3);
  c.right_path = st.Text(base + 4);
  c.left_sha256 = st.Text(base + 5);
  c.right_sha256 = st.Text(base + 6);
  c.calibration_id = st.Text(base + 7);
  c.sidecar_json = st.Text(base + 8);
  c.complete = st.Int(base + 9) != 0;
  c.study = st.Text(base + 10);
  return c;
}

}  // namespace

std::optional<SpecimenRecord> ResultsStore::FindSpecimen(const std::string& code) {
  SqliteStatement st(db_, std::string("SELECT ") + kSpecimenColumns + " FROM specimens WHERE code = ?");
  st.Bind(1, code);
  if (!st.Step()) return std::nullopt;
  return ReadSpecimen(st);
}

std::optional<SpecimenRecord> ResultsStore::GetSpecimen(std::int64_t id) {
  SqliteStatement st(db_, std::string("SELECT ") + kSpecimenColumns + " FROM specimens WHERE id = ?");
  st.Bind(1, id);
  if (!st.Step()) return std::nullopt;
  return ReadSpecimen(st);
}

void ResultsStore::AddCalibration(const CalibrationRecord& c) {
  RequireWritable("record a calibration");
  if (c.id.empty()) ThrowBadInput("a calibration record needs an id");
  SqliteStatement st(db_,
                     "INSERT OR IGNORE INTO calibrations (id, created_utc, file_path, yaml, rms_px, baseline_mm, "
                     "left_serial, right_serial) VALUES (?,?,?,?,?,?,?,?)");
  st.Bind(1, c.id).Bind(2, c.created_utc.empty() ? UtcNowIso8601() : c.created_utc).Bind(3, c.file_path);
  st.Bind(4, c.yaml).Bind(5, c.rms_px).Bind(6, c.baseline_mm).Bind(7, c.left_serial).Bind(8, c.right_serial);
  st.Run();
}

std::optional<CalibrationRecord> ResultsStore::GetCalibration(const std::string& id) {
  SqliteStatement st(db_,
                     "SELECT id, created_utc, file_path, yaml, coalesce(rms_px, -1), coalesce(baseline_mm, 0), "
                     "left_serial, right_serial FROM calibrations WHERE id = ?");
  st.Bind(1, id);
  if (!st.Step()) return std::nullopt;
  CalibrationRecord c;
  c.id = st.Text(0);
  c.created_utc = st.Text(1);
  c.file_path = st.Text(2);
  c.yaml = st.Text(3);
  c.rms_px = st.Double(4);
  c.baseline_mm = st.Double(5);
  c.left_serial = st.Text(6);
  c.right_serial = st.Text(7);
  return c;
}

std::int64_t ResultsStore::AddCapture(CaptureRecord c) {
  RequireWritable("record a capture");
  if (c.captured_utc.empty()) c.captured_utc = UtcNowIso8601();
  SqliteStatement st(db_,
                     "INSERT INTO captures (specimen_id, captured_utc, left_path, right_path, left_sha256, "
                     "right_sha256, calibration_id, sidecar_json, complete, study) VALUES (?,?,?,?,?,?,?,?,?,?)");
  st.Bind(1, c.specimen_id).Bind(2, c.captured_utc).Bind(3, c.left_path).Bind(4, c.right_path);
  st.Bind(5, c.left_sha256).Bind(6, c.right_sha256);
  if (c.calibration_id.empty()) st.BindNull(7);
  else st.Bind(7, c.calibration_id);
  st.Bind(8, c.sidecar_json).Bind(9, static_cast<std::int64_t>(c.complete ? 1 : 0)).Bind(10, c.study);
  st.Run();
  return db_.LastInsertId();
}

std::optional<CaptureRecord> ResultsStore::GetCapture(std::int64_t id) {
  SqliteStatement st(db_, std::string("SELECT ") + kCaptureColumns + " FROM captures c WHERE c.id = ?");
  st.Bind(1, id);
  if (!st.Step()) return std::nullopt;
  return ReadCapture(st, 0);
}

std::int64_t ResultsStore::InsertMeasurement(const MeasurementRecord& m) {
  SqliteStatement st(db_,
                     "INSERT INTO measurements (capture_id, created_utc, software_version, valid_fraction, "
                     "result_json, regrade_of) VALUES (?,?,?,?,?,?)");
  st.Bind(1, m.capture_id).Bind(2, m.created_utc).Bind(3, m.software_version).Bind(4, m.valid_fraction);
  st.Bind(5, m.result_json);
  if (m.regrade_of > 0) st.Bind(6, m.regrade_of);
  else st.BindNull(6);
  st.Run();
  const std::int64_t id = db_.LastInsertId();
  SqliteStatement feature(db_, "INSERT INTO measurement_features (measurement_id, name, value) VALUES (?,?,?)");
  for (const auto& [name, value] : m.features) {
    feature.Reset();
    feature.Bind(1, id).Bind(2, name);
    if (std::isfinite(value)) feature.Bind(3, value);
    else feature.BindNull(3);
    feature.Run();
  }
  SqliteStatement grade(db_,
                        "INSERT INTO grades (measurement_id, standard, value, continuous_score, model_id) "
                        "VALUES (?,?,?,?,?)");
  for (const GradeRecord& g : m.grades) {
    grade.Reset();
    grade.Bind(1, id).Bind(2, g.standard).Bind(3, g.value).Bind(4, g.continuous_score).Bind(5, g.model_id).Run();
  }
  return id;
}

std::int64_t ResultsStore::AddMeasurement(MeasurementRecord m) {
  RequireWritable("store a measurement");
  if (m.created_utc.empty()) m.created_utc = UtcNowIso8601();
  SqliteTransaction tx(db_);
  const std::int64_t id = InsertMeasurement(m);
  tx.Commit();
  return id;
}

std::int64_t ResultsStore::AddRegrade(MeasurementRecord m) {
  RequireWritable("store a re-grade");
  if (m.created_utc.empty()) m.created_utc = UtcNowIso8601();
  SqliteTransaction tx(db_);
  // Read inside the write transaction, so two re-grades of one capture cannot name the same parent.
  SqliteStatement latest(db_, "SELECT max(id) FROM measurements WHERE capture_id = ?");
  latest.Bind(1, m.capture_id);
  if (!GetCapture(m.capture_id)) {
    ThrowBadInput("capture " + std::to_string(m.capture_id) + " is not in '" + db_.path() + "'; nothing to re-grade");
  }
  m.regrade_of = latest.Step() && !latest.IsNull(0) ? latest.Int(0) : 0;
  const std::int64_t id = InsertMeasurement(m);
  tx.Commit();
  return id;
}

std::int64_t ResultsStore::OverrideGrade(std::int64_t grade_id, double new_value, const std::string& who,
                                         const std::string& reason) {
  RequireWritable("override a grade");
  if (who.empty()) ThrowBadInput("a grade override must name who made it");
  if (reason.find_first_not_of(" \t\n") == std::string::npos) {
    ThrowBadInput("a grade override needs a reason (it is kept in the audit log and printed on reports)");
  }
  SqliteTransaction tx(db_);
  // The old value is the effective one: the newest override, else the measured grade.
  SqliteStatement old(db_,
                      "SELECT coalesce((SELECT new_value FROM overrides WHERE grade_id = g.id ORDER BY id DESC "
                      "LIMIT 1), g.value) FROM grades g WHERE g.id = ?");
  old.Bind(1, grade_id);
  if (!old.Step()) ThrowBadInput("grade " + std::to_string(grade_id) + " does not exist");
  const double old_value = old.Double(0);
  SqliteStatement st(db_,
                     "INSERT INTO overrides (grade_id, who, when_utc, old_value, new_value, reason) "
                     "VALUES (?,?,?,?,?,?)");
  st.Bind(1, grade_id).Bind(2, who).Bind(3, UtcNowIso8601()).Bind(4, old_value).Bind(5, new_value).Bind(6, reason);
  st.Run();
  const std::int64_t id = db_.LastInsertId();
  tx.Commit();
  return id;
}

std::int64_t ResultsStore::AddTest(TestRecord t) {
  RequireWritable("add a test");
  if (t.code.empty()) ThrowBadInput("a test needs an ID");
  if (t.created_utc.empty()) t.created_utc = UtcNowIso8601();
  SqliteTransaction tx(db_);
  SqliteStatement st(db_, "INSERT INTO tests (code, test_method, created_utc) VALUES (?,?,?)");
  st.Bind(1, t.code).Bind(2, t.test_method).Bind(3, t.created_utc);
  try {
    st.Run();
  } catch (const Error&) {
    ThrowBadInput("test ID '" + t.code + "' is already used");
  }
  const std::int64_t id = db_.LastInsertId();
  SqliteStatement member(db_, "INSERT INTO test_specimens (test_id, specimen_id, position) VALUES (?,?,?)");
  for (std::size_t i = 0; i < t.specimen_ids.size(); ++i) {
    member.Reset();
    member.Bind(1, id).Bind(2, t.specimen_ids[i]).Bind(3, static_cast<std::int64_t>(i)).Run();
  }
  tx.Commit();
  return id;
}

std::optional<TestRecord> ResultsStore::GetTest(const std::string& code) {
  SqliteStatement st(db_, "SELECT id, code, test_method, created_utc FROM tests WHERE code = ?");
  st.Bind(1, code);
  if (!st.Step()) return std::nullopt;
  TestRecord t;
  t.id = st.Int(0);
  t.code = st.Text(1);
  t.test_method = st.Text(2);
  t.created_utc = st.Text(3);
  SqliteStatement members(db_, "SELECT specimen_id FROM test_specimens WHERE test_id = ? ORDER BY position");
  members.Bind(1, t.id);
  while (members.Step()) t.specimen_ids.push_back(members.Int(0));
  return t;
}

void ResultsStore::AddSpecimenToTest(const std::string& test_code, std::int64_t specimen_id) {
  RequireWritable("add a specimen to a test");
  SqliteTransaction tx(db_);
  const auto test = GetTest(test_code);
  if (!test) ThrowBadInput("test ID '" + test_code + "' does not exist; start the test first");
  const auto specimen = GetSpecimen(specimen_id);
  if (!specimen) ThrowBadInput("specimen " + std::to_string(specimen_id) + " does not exist");
  if (std::find(test->specimen_ids.begin(), test->specimen_ids.end(), specimen_id) != test->specimen_ids.end()) {
    ThrowBadInput("specimen '" + specimen->code + "' is already in test '" + test_code + "'");
  }
  if (test->specimen_ids.size() >= kSpecimensPerTest) {
    ThrowBadInput("test '" + test_code + "' already has its " + std::to_string(kSpecimensPerTest) +
                  " specimens; start a new test for '" + specimen->code + "'");
  }
  SqliteStatement member(db_, "INSERT INTO test_specimens (test_id, specimen_id, position) VALUES (?,?,?)");
  member.Bind(1, test->id).Bind(2, specimen_id).Bind(3, static_cast<std::int64_t>(test->specimen_ids.size())).Run();
  tx.Commit();
}

std::optional<TestRecord> ResultsStore::TestOfSpecimen(std::int64_t specimen_id) {
  SqliteStatement st(db_,
                     "SELECT t.code FROM test_specimens ts JOIN tests t ON t.id = ts.test_id WHERE ts.specimen_id = ? "
                     "ORDER BY t.id LIMIT 1");
  st.Bind(1, specimen_id);
  if (!st.Step()) return std::nullopt;
  return GetTest(st.Text(0));
}

void ResultsStore::AddModel(const ModelRecord& m) {
  RequireWritable("register a model");
  SqliteTransaction tx(db_);
  if (m.active) {
    SqliteStatement off(db_, "UPDATE models SET active = 0 WHERE kind = ?");
    off.Bind(1, m.kind).Run();
  }
  SqliteStatement st(db_,
                     "INSERT INTO models (id, kind, version, file_path, created_utc, active) VALUES (?,?,?,?,?,?) "
                     "ON CONFLICT(id) DO UPDATE SET active = excluded.active, file_path = excluded.file_path");
  st.Bind(1, m.id).Bind(2, m.kind).Bind(3, m.version).Bind(4, m.file_path);
  st.Bind(5, m.created_utc.empty() ? UtcNowIso8601() : m.created_utc).Bind(6, static_cast<std::int64_t>(m.active));
  st.Run();
  tx.Commit();
}

std::optional<ModelRecord> ResultsStore::ActiveModel(const std::string& kind) {
  SqliteStatement st(db_, "SELECT id, kind, version, file_path, created_utc FROM models WHERE kind = ? AND active = 1");
  st.Bind(1, kind);
  if (!st.Step()) return std::nullopt;
  return ModelRecord{st.Text(0), st.Text(1), st.Text(2), st.Text(3), st.Text(4), true};
}

namespace {

// Bound parameters per IN (...) list: far below SQLite's limit, large enough that a history of
// thousands of rows takes a handful of statements.
constexpr std::size_t kIdsPerBatch = 400;

std::string Placeholders(std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += i ? ",?" : "?";
  return out;
}

}  // namespace

void ResultsStore::LoadDetails(std::vector<MeasurementRecord*>& measurements,
                               std::map<std::int64_t, std::vector<OverrideRecord>>* overrides) {
  std::map<std::int64_t, MeasurementRecord*> by_id;
  for (MeasurementRecord* m : measurements) by_id[m->id] = m;
  std::vector<std::int64_t> ids;
  for (const auto& [id, m] : by_id) ids.push_back(id);
  for (std::size_t begin = 0; begin < ids.size(); begin += kIdsPerBatch) {
    const std::size_t n = std::min(kIdsPerBatch, ids.size() - begin);
    const std::string in = "(" + Placeholders(n) + ")";
    auto bind = [&](SqliteStatement& st) {
      for (std::size_t i = 0; i < n; ++i) st.Bind(static_cast<int>(i + 1), ids[begin + i]);
    };
    SqliteStatement grades(db_,
                           "SELECT measurement_id, id, standard, value, continuous_score, model_id FROM grades "
                           "WHERE measurement_id IN " + in + " ORDER BY id");
    bind(grades);
    while (grades.Step()) {
      by_id.at(grades.Int(0))->grades.push_back(
          {grades.Int(1), grades.Text(2), grades.Double(3), grades.OptionalDouble(4), grades.Text(5)});
    }
    SqliteStatement features(db_,
                             "SELECT measurement_id, name, value FROM measurement_features WHERE measurement_id IN " + in);
    bind(features);
    while (features.Step()) {
      by_id.at(features.Int(0))->features[features.Text(1)] = features.IsNull(2) ? std::nan("") : features.Double(2);
    }
    if (!overrides) continue;
    SqliteStatement st(db_,
                       "SELECT g.measurement_id, o.id, o.grade_id, o.who, o.when_utc, o.old_value, o.new_value, o.reason "
                       "FROM overrides o JOIN grades g ON g.id = o.grade_id WHERE g.measurement_id IN " + in +
                       " ORDER BY o.id");
    bind(st);
    while (st.Step()) {
      (*overrides)[st.Int(0)].push_back(
          {st.Int(1), st.Int(2), st.Text(3), st.Text(4), st.Double(5), st.Double(6), st.Text(7)});
    }
  }
}

namespace {

constexpr const char* kMeasurementColumns =
    "m.id, m.capture_id, m.created_utc, m.software_version, m.valid_fraction, m.result_json, coalesce(m.regrade_of, 0)";
constexpr int kMeasurementColumnCount = 7;

MeasurementRecord ReadMeasurement(const SqliteStatement& st, int base) {
  MeasurementRecord m;
  m.id = st.Int(base + 0);
  m.capture_id = st.Int(base + 1);
  m.created_utc = st.Text(base + 2);
  m.software_version = st.Text(base + 3);
  m.valid_fraction = st.Double(base + 4);
  m.result_json = st.Text(base + 5);
  m.regrade_of = st.Int(base + 6);
  return m;
}

}  // namespace

std::vector<MeasurementRecord> ResultsStore::MeasurementsOfCapture(std::int64_t capture_id) {
  std::vector<MeasurementRecord> out;
  SqliteStatement st(db_, std::string("SELECT ") + kMeasurementColumns +
                              " FROM measurements m WHERE m.capture_id = ? ORDER BY m.id");
  st.Bind(1, capture_id);
  while (st.Step()) out.push_back(ReadMeasurement(st, 0));
  std::vector<MeasurementRecord*> pointers;
  for (auto& m : out) pointers.push_back(&m);
  LoadDetails(pointers, nullptr);
  return out;
}

std::vector<ResultRow> ResultsStore::Query(const ResultQuery& q) {
  // s.<columns>: qualify every specimen column.
  std::string spec_cols;
  {
    std::string cols = kSpecimenColumns;
    std::size_t start = 0;
    while (start < cols.size()) {
      std::size_t end = cols.find(',', start);
      if (end == std::string::npos) end = cols.size();
      std::string name = cols.substr(start, end - start);
      name.erase(0, name.find_first_not_of(' '));
      spec_cols += (spec_cols.empty() ? "s." : ", s.") + name;
      start = end + 1;
    }
  }
  std::string sql = std::string("SELECT ") + kMeasurementColumns + ", " + kCaptureColumns + ", " + spec_cols +
        ", coalesce((SELECT t.code FROM test_specimens ts JOIN tests t ON t.id = ts.test_id"
        " WHERE ts.specimen_id = s.id ORDER BY t.id LIMIT 1), '')"
        " FROM measurements m JOIN captures c ON c.id = m.capture_id JOIN specimens s ON s.id = c.specimen_id"
        " WHERE 1=1";
  std::vector<std::string> params;
  if (!q.from_date.empty()) {
    sql += " AND substr(m.created_utc, 1, 10) >= ?";
    params.push_back(q.from_date.substr(0, 10));
  }
  if (!q.to_date.empty()) {
    sql += " AND substr(m.created_utc, 1, 10) <= ?";
    params.push_back(q.to_date.substr(0, 10));
  }
  if (!q.lot.empty()) {
    sql += " AND s.lot = ?";
    params.push_back(q.lot);
  }
  if (!q.specimen_code.empty()) {
    sql += " AND s.code = ?";
    params.push_back(q.specimen_code);
  }
  if (!q.test_method.empty()) {
    sql += " AND s.test_method = ?";
    params.push_back(q.test_method);
  }
  if (!q.test_code.empty()) {
    sql += " AND s.id IN (SELECT ts.specimen_id FROM test_specimens ts JOIN tests t ON t.id = ts.test_id"
           " WHERE t.code = ?)";
    params.push_back(q.test_code);
  }
  if (!q.study.empty()) {
    sql += " AND c.study = ?";
    params.push_back(q.study);
  }
  if (q.latest_only) sql += " AND m.id = (SELECT max(m2.id) FROM measurements m2 WHERE m2.capture_id = m.capture_id)";
  if (!q.test_code.empty()) {
    // A test's report lists its specimens in the test's order, each one's results oldest first.
    sql += " ORDER BY (SELECT ts.position FROM test_specimens ts JOIN tests t ON t.id = ts.test_id"
           " WHERE t.code = ? AND ts.specimen_id = s.id), m.created_utc, m.id";
    params.push_back(q.test_code);
  } else {
    sql += " ORDER BY m.created_utc, m.id";
  }
  SqliteStatement st(db_, sql);
  for (std::size_t i = 0; i < params.size(); ++i) st.Bind(static_cast<int>(i + 1), params[i]);
  std::vector<ResultRow> rows;
  constexpr int kCaptureBase = kMeasurementColumnCount;
  constexpr int kSpecimenBase = kCaptureBase + kCaptureColumnCount;
  while (st.Step()) {
    ResultRow row;
    row.measurement = ReadMeasurement(st, 0);
    row.capture = ReadCapture(st, kCaptureBase);
    row.specimen = ReadSpecimen(st, kSpecimenBase);
    row.test_code = st.Text(kSpecimenBase + 11);
    rows.push_back(std::move(row));
  }
  std::vector<MeasurementRecord*> pointers;
  for (auto& row : rows) pointers.push_back(&row.measurement);
  std::map<std::int64_t, std::vector<OverrideRecord>> overrides;
  LoadDetails(pointers, &overrides);
  std::vector<ResultRow> out;
  for (ResultRow& row : rows) {
    if (auto it = overrides.find(row.measurement.id); it != overrides.end()) row.overrides = std::move(it->second);
    if (q.grade_min || q.grade_max) {
      double grade = std::nan("");
      for (const auto& g : row.measurement.grades) {
        const bool bounded = !q.grade_standards.empty()
                                 ? std::find(q.grade_standards.begin(), q.grade_standards.end(), g.standard) !=
                                       q.grade_standards.end()
                                 : q.test_method.empty() || g.standard == q.test_method;
        if (bounded) {
          grade = row.EffectiveGrade(g.standard);
          break;
        }
      }
      if (!std::isfinite(grade)) continue;
      if (q.grade_min && grade < *q.grade_min) continue;
      if (q.grade_max && grade > *q.grade_max) continue;
    }
    out.push_back(std::move(row));
  }
  return out;
}

bool ResultsStore::CheckIntegrity(std::string* problem) {
  SqliteStatement integrity(db_, "PRAGMA integrity_check");
  integrity.Step();
  const std::string result = integrity.Text(0);
  if (result != "ok") {
    if (problem) *problem = result;
    return false;
  }
  SqliteStatement fk(db_, "PRAGMA foreign_key_check");
  if (fk.Step()) {
    if (problem) *problem = "foreign key violation in table " + fk.Text(0);
    return false;
  }
  return true;
}

}  // namespace fabricqa
