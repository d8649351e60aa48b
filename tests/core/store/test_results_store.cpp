#include <gtest/gtest.h>

#include <sqlite3.h>

#include <filesystem>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/store/results_store.h"

namespace fabricqa {
namespace fs = std::filesystem;
namespace {

std::string FreshPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "fqa_store_tests";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  return path.string();
}

MeasurementRecord Measurement(std::int64_t capture_id, double tm124, double astm, std::string created = {}) {
  MeasurementRecord m;
  m.capture_id = capture_id;
  m.created_utc = std::move(created);
  m.software_version = "test";
  m.valid_fraction = 0.99;
  m.result_json = "{}";
  m.features = {{"wrinkle.amplitude_mm", 0.7}, {"pilling.Np", 12}};
  m.grades = {{0, "AATCC TM124", tm124, tm124 + 0.1, "smoothness_tm124_v1"}, {0, "ASTM D3512", astm, {}, "pilling_v1"}};
  return m;
}

std::int64_t AddGraded(ResultsStore& store, const std::string& code, const std::string& lot, double tm124,
                       const std::string& created) {
  SpecimenRecord s;
  s.code = code;
  s.lot = lot;
  s.test_method = "AATCC TM124";
  const std::int64_t sid = store.AddSpecimen(s);
  CaptureRecord c;
  c.specimen_id = sid;
  c.left_path = "/data/" + code + "_L.png";
  c.right_path = "/data/" + code + "_R.png";
  c.left_sha256 = std::string(64, 'a');
  c.right_sha256 = std::string(64, 'b');
  const std::int64_t cid = store.AddCapture(c);
  return store.AddMeasurement(Measurement(cid, tm124, 4, created));
}

}  // namespace

TEST(ResultsStore, CreatesSchemaWithWalAndForeignKeys) {
  const std::string path = FreshPath("schema.sqlite");
  auto store = ResultsStore::Open(path);
  EXPECT_EQ(store->schema_version(), ResultsStore::kSchemaVersion);
  EXPECT_TRUE(store->CheckIntegrity());
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(raw, "PRAGMA journal_mode", -1, &st, nullptr);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "wal");
  sqlite3_finalize(st);
  sqlite3_close(raw);
  // Reopening does not migrate again.
  store.reset();
  EXPECT_EQ(ResultsStore::Open(path)->schema_version(), ResultsStore::kSchemaVersion);
}

TEST(ResultsStore, SpecimenIdsAreUniqueAndForeignKeysEnforced) {
  auto store = ResultsStore::Open(FreshPath("unique.sqlite"));
  SpecimenRecord s;
  s.code = "S-001";
  store->AddSpecimen(s);
  try {
    store->AddSpecimen(s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("already used"), std::string::npos);
  }
  CaptureRecord orphan;
  orphan.specimen_id = 999;
  orphan.left_path = orphan.right_path = "x";
  EXPECT_THROW(store->AddCapture(orphan), Error);
}

TEST(ResultsStore, MeasurementsGradesAndOverridesRoundTrip) {
  auto store = ResultsStore::Open(FreshPath("roundtrip.sqlite"));
  const std::int64_t mid = AddGraded(*store, "S-1", "LOT-A", 3.5, "2026-03-01T10:00:00.000Z");
  auto rows = store->Query({});
  ASSERT_EQ(rows.size(), 1u);
  const ResultRow& row = rows[0];
  EXPECT_EQ(row.measurement.id, mid);
  EXPECT_EQ(row.specimen.code, "S-1");
  EXPECT_EQ(row.capture.left_sha256, std::string(64, 'a'));
  ASSERT_EQ(row.measurement.grades.size(), 2u);
  EXPECT_DOUBLE_EQ(row.EffectiveGrade("AATCC TM124"), 3.5);
  EXPECT_DOUBLE_EQ(row.measurement.features.at("pilling.Np"), 12);
  ASSERT_TRUE(row.measurement.grades[0].continuous_score);

  const std::int64_t grade_id = row.measurement.grades[0].id;
  EXPECT_THROW(store->OverrideGrade(grade_id, 3.0, "alice", "   "), Error);
  EXPECT_THROW(store->OverrideGrade(grade_id, 3.0, "", "reason"), Error);
  store->OverrideGrade(grade_id, 3.0, "alice", "specimen edge curled during capture");
  store->OverrideGrade(grade_id, 4.0, "bob", "second look under the lamp");
  rows = store->Query({});
  ASSERT_EQ(rows[0].overrides.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].overrides[0].old_value, 3.5);
  EXPECT_DOUBLE_EQ(rows[0].overrides[1].old_value, 3.0);
  EXPECT_EQ(rows[0].overrides[1].who, "bob");
  EXPECT_DOUBLE_EQ(rows[0].EffectiveGrade("AATCC TM124"), 4.0);
  // The measured grade itself is unchanged: the audit log shows both.
  EXPECT_DOUBLE_EQ(rows[0].measurement.grades[0].value, 3.5);
}

TEST(ResultsStore, QueryFiltersByDateLotMethodAndGrade) {
  auto store = ResultsStore::Open(FreshPath("query.sqlite"));
  AddGraded(*store, "A1", "LOT-A", 2.0, "2026-01-10T08:00:00.000Z");
  AddGraded(*store, "A2", "LOT-A", 3.5, "2026-02-10T08:00:00.000Z");
  AddGraded(*store, "B1", "LOT-B", 5.0, "2026-03-10T08:00:00.000Z");
  ResultQuery q;
  q.lot = "LOT-A";
  EXPECT_EQ(store->Query(q).size(), 2u);
  q = {};
  q.from_date = "2026-02-01";
  q.to_date = "2026-03-10";
  EXPECT_EQ(store->Query(q).size(), 2u);
  q.to_date = "2026-03-09";
  EXPECT_EQ(store->Query(q).size(), 1u);
  q = {};
  q.test_method = "AATCC TM124";
  q.grade_min = 3.0;
  EXPECT_EQ(store->Query(q).size(), 2u);
  q.grade_max = 4.0;
  ASSERT_EQ(store->Query(q).size(), 1u);
  EXPECT_EQ(store->Query(q)[0].specimen.code, "A2");
  q = {};
  q.from_date = "2027-01-01";
  EXPECT_TRUE(store->Query(q).empty());
}

TEST(ResultsStore, QueryFiltersByTheGradeOfANamedStandard) {
  // A fuzzing grade is no specimen's test method: the filter names the standard it bounds.
  constexpr const char* kFuzzing = "Cotton Incorporated fuzzing scale";
  auto store = ResultsStore::Open(FreshPath("grade_standard.sqlite"));
  const std::int64_t f2 = AddGraded(*store, "F2", "L", 5.0, "2026-01-10T08:00:00.000Z");
  AddGraded(*store, "F5", "L", 2.0, "2026-01-11T08:00:00.000Z");
  AddGraded(*store, "NONE", "L", 3.0, "2026-01-12T08:00:00.000Z");  // no fuzzing grade
  auto rows = store->Query({});
  ASSERT_EQ(rows.size(), 3u);
  // Re-grade F2 and F5 with a fuzzing grade each (the newest measurement is the one queried).
  for (const ResultRow& row : rows) {
    if (row.specimen.code == "NONE") continue;
    MeasurementRecord m = Measurement(row.capture.id, row.EffectiveGrade("AATCC TM124"), 4);
    m.grades.push_back({0, kFuzzing, row.specimen.code == "F2" ? 2.0 : 5.0, {}, "fuzzing_cotton_v1"});
    store->AddMeasurement(m);
  }
  ResultQuery q;
  q.grade_standards = {kFuzzing};
  q.grade_min = 1;
  q.grade_max = 3;
  rows = store->Query(q);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].specimen.code, "F2");
  EXPECT_NE(rows[0].measurement.id, f2);  // the re-grade, not the first measurement
  q.grade_min = 4;
  q.grade_max = 6;
  rows = store->Query(q);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].specimen.code, "F5");
  // Without grade_standards the bound is on test_method's grade (smoothness SA-2..5 here), as before.
  q.grade_standards.clear();
  q.test_method = "AATCC TM124";
  q.grade_min = 4.5;
  rows = store->Query(q);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].specimen.code, "F2");
  // One of several standards: the pilling grade is stored under the specimen's method.
  q = {};
  q.grade_standards = {"ASTM D4970", "ASTM D3512", "ISO 12945"};
  q.grade_min = 4;
  EXPECT_EQ(store->Query(q).size(), 3u);
  q.grade_min = 4.5;
  EXPECT_TRUE(store->Query(q).empty());
}

TEST(ResultsStore, RegradeKeepsTheOldMeasurement) {
  auto store = ResultsStore::Open(FreshPath("regrade.sqlite"));
  AddGraded(*store, "R1", "L", 2.0, "2026-01-10T08:00:00.000Z");
  const auto first = store->Query({});
  store->AddMeasurement(Measurement(first[0].capture.id, 3.0, 4, "2026-01-11T08:00:00.000Z"));
  auto latest = store->Query({});
  ASSERT_EQ(latest.size(), 1u);
  EXPECT_DOUBLE_EQ(latest[0].EffectiveGrade("AATCC TM124"), 3.0);
  ResultQuery all;
  all.latest_only = false;
  EXPECT_EQ(store->Query(all).size(), 2u);
  EXPECT_EQ(store->MeasurementsOfCapture(first[0].capture.id).size(), 2u);
}

TEST(ResultsStore, TriplicateTestsAndModels) {
  auto store = ResultsStore::Open(FreshPath("tests.sqlite"));
  std::vector<std::int64_t> ids;
  for (const char* code : {"T-1a", "T-1b", "T-1c"}) {
    SpecimenRecord s;
    s.code = code;
    ids.push_back(store->AddSpecimen(s));
  }
  store->AddTest({0, "T-1", "ASTM D3512", "", ids});
  const auto t = store->GetTest("T-1");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->specimen_ids, ids);
  EXPECT_THROW(store->AddTest({0, "T-1", "ASTM D3512", "", {}}), Error);

  store->AddModel({"pilling_v1", "pilling", "1", "/m/p1.json", "", true});
  store->AddModel({"pilling_v2", "pilling", "2", "/m/p2.json", "", true});
  ASSERT_TRUE(store->ActiveModel("pilling"));
  EXPECT_EQ(store->ActiveModel("pilling")->id, "pilling_v2");
  EXPECT_FALSE(store->ActiveModel("smoothness"));
}

TEST(ResultsStore, CorruptOrForeignFilesAreRefusedAndNeverOverwritten) {
  const std::string garbage = FreshPath("garbage.sqlite");
  const std::string bytes(4096, 'x');
  WriteFileAtomically(garbage, bytes);
  try {
    ResultsStore::Open(garbage);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find(garbage), std::string::npos);
  }
  EXPECT_EQ(ReadFileBytes(garbage), bytes);

  const std::string foreign = FreshPath("foreign.sqlite");
  sqlite3* raw = nullptr;
  sqlite3_open(foreign.c_str(), &raw);
  sqlite3_exec(raw, "CREATE TABLE recipes (name TEXT)", nullptr, nullptr, nullptr);
  sqlite3_close(raw);
  try {
    ResultsStore::Open(foreign);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a FabricQA results database"), std::string::npos);
  }
}

TEST(ResultsStore, ReadOnlyModeReadsButRefusesWrites) {
  const std::string path = FreshPath("readonly.sqlite");
  AddGraded(*ResultsStore::Open(path), "RO-1", "L", 4.0, "2026-01-10T08:00:00.000Z");
  auto ro = ResultsStore::Open(path, SqliteDb::Mode::kReadOnly);
  EXPECT_TRUE(ro->read_only());
  EXPECT_EQ(ro->Query({}).size(), 1u);
  SpecimenRecord s;
  s.code = "RO-2";
  try {
    ro->AddSpecimen(s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("read-only"), std::string::npos);
  }
  EXPECT_THROW(ResultsStore::Open(FreshPath("missing.sqlite"), SqliteDb::Mode::kReadOnly), Error);
}

TEST(ResultsStore, NewerSchemaIsRefused) {
  const std::string path = FreshPath("newer.sqlite");
  ResultsStore::Open(path);
  sqlite3* raw = nullptr;
  sqlite3_open(path.c_str(), &raw);
  sqlite3_exec(raw, "INSERT INTO schema_version VALUES (99, 'future')", nullptr, nullptr, nullptr);
  sqlite3_close(raw);
  try {
    ResultsStore::Open(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos);
  }
}

}  // namespace fabricqa
