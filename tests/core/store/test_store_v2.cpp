// Schema v2: a v1 file is migrated in place with its rows intact; re-grades attach to the same
// capture and name what they re-graded; triplicate tests grow specimen by specimen; repeatability
// studies group captures; Query reads its details in batches and returns what the per-capture
// reads return.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <cmath>
#include <filesystem>

#include "core/common/error.h"
#include "core/store/results_store.h"
#include "core/store/schema.h"

namespace fabricqa {
namespace fs = std::filesystem;
namespace {

std::string FreshPath(const std::string& name) {
  // tmpfs when there is one: the store syncs every transaction (synchronous = FULL), and the
  // batched-query test makes over a thousand of them.
  std::error_code ec;
  const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
  const fs::path dir = base / "fqa_store_v2_tests";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  return path.string();
}

void Exec(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK) << (error ? error : "");
}

MeasurementRecord Measurement(std::int64_t capture_id, double tm124, double astm, const std::string& created) {
  MeasurementRecord m;
  m.capture_id = capture_id;
  m.created_utc = created;
  m.software_version = "test";
  m.valid_fraction = 0.97;
  m.result_json = "{\"k\":1}";
  m.features = {{"wrinkle.amplitude_mm", 0.1 * tm124}, {"pilling.Np", astm * 3}, {"pilling.missing", std::nan("")}};
  m.grades = {{0, "AATCC TM124", tm124, tm124 + 0.05, "smooth_v1"}, {0, "ASTM D3512", astm, {}, "pill_v1"}};
  return m;
}

std::int64_t Specimen(ResultsStore& store, const std::string& code, const std::string& lot = "L") {
  SpecimenRecord s;
  s.code = code;
  s.lot = lot;
  s.test_method = "AATCC TM124";
  return store.AddSpecimen(s);
}

std::int64_t Capture(ResultsStore& store, std::int64_t specimen_id, const std::string& study = {}) {
  CaptureRecord c;
  c.specimen_id = specimen_id;
  c.left_path = "/d/l.png";
  c.right_path = "/d/r.png";
  c.left_sha256 = std::string(64, 'a');
  c.right_sha256 = std::string(64, 'b');
  c.study = study;
  return store.AddCapture(c);
}

}  // namespace

TEST(StoreV2, VersionOneFileIsMigratedWithItsRowsKept) {
  const std::string path = FreshPath("v1.sqlite");
  {
    // A file exactly as FabricQA with schema 1 wrote it.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    Exec(db, "CREATE TABLE schema_version (version INTEGER NOT NULL, applied_utc TEXT NOT NULL)");
    Exec(db, kMigrations[0]);
    Exec(db, "INSERT INTO schema_version VALUES (1, '2026-01-01T00:00:00Z')");
    Exec(db, "INSERT INTO specimens (id, code, lot, created_utc) VALUES (1, 'OLD-1', 'LOT-A', '2026-01-01T00:00:00Z')");
    Exec(db, "INSERT INTO captures (id, specimen_id, captured_utc, left_path, right_path, left_sha256, right_sha256) "
             "VALUES (1, 1, '2026-01-01T00:00:00Z', '/l.png', '/r.png', 'aa', 'bb')");
    Exec(db, "INSERT INTO measurements VALUES (1, 1, '2026-01-01T00:00:01Z', 'v0.1', 0.9, '{}')");
    Exec(db, "INSERT INTO grades VALUES (1, 1, 'AATCC TM124', 3.5, 3.4, 'm1')");
    Exec(db, "INSERT INTO measurement_features VALUES (1, 'wrinkle.amplitude_mm', 0.42)");
    Exec(db, "INSERT INTO overrides VALUES (1, 1, 'ann', '2026-01-02T00:00:00Z', 3.5, 3.0, 'visual check')");
    sqlite3_close(db);
  }
  // Read-only cannot upgrade, and says so without touching the file.
  EXPECT_THROW(ResultsStore::Open(path, SqliteDb::Mode::kReadOnly), Error);
  auto store = ResultsStore::Open(path);
  EXPECT_EQ(store->schema_version(), 2);
  EXPECT_TRUE(store->CheckIntegrity());
  const auto rows = store->Query({});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].specimen.code, "OLD-1");
  EXPECT_EQ(rows[0].capture.study, "");
  EXPECT_EQ(rows[0].measurement.regrade_of, 0);
  EXPECT_DOUBLE_EQ(rows[0].measurement.features.at("wrinkle.amplitude_mm"), 0.42);
  EXPECT_DOUBLE_EQ(rows[0].EffectiveGrade("AATCC TM124"), 3.0);
  // The migrated file takes v2 writes: a re-grade of the old capture.
  const std::int64_t regrade = store->AddRegrade(Measurement(1, 4.0, 4.5, "2026-02-01T00:00:00Z"));
  const auto after = store->MeasurementsOfCapture(1);
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[1].id, regrade);
  EXPECT_EQ(after[1].regrade_of, 1);
  store.reset();
  // Opening again does not migrate twice.
  EXPECT_EQ(ResultsStore::Open(path)->schema_version(), 2);
}

TEST(StoreV2, RegradeKeepsTheOldResultAndNamesIt) {
  auto store = ResultsStore::Open(FreshPath("regrade.sqlite"));
  const std::int64_t capture = Capture(*store, Specimen(*store, "S1"));
  const std::int64_t first = store->AddMeasurement(Measurement(capture, 2.0, 3.0, "2026-03-01T00:00:00Z"));
  const auto grade_id = store->MeasurementsOfCapture(capture)[0].grades[0].id;
  store->OverrideGrade(grade_id, 2.5, "ann", "looked smoother");
  const std::int64_t second = store->AddRegrade(Measurement(capture, 3.0, 3.5, "2026-03-02T00:00:00Z"));
  const std::int64_t third = store->AddRegrade(Measurement(capture, 3.5, 3.5, "2026-03-03T00:00:00Z"));
  const auto all = store->MeasurementsOfCapture(capture);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[1].regrade_of, first);
  EXPECT_EQ(all[2].regrade_of, second);
  EXPECT_EQ(all[2].id, third);
  ResultQuery latest;
  const auto rows = store->Query(latest);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].EffectiveGrade("AATCC TM124"), 3.5);
  EXPECT_TRUE(rows[0].overrides.empty());  // the override belongs to the first measurement
  ResultQuery history;
  history.latest_only = false;
  const auto kept = store->Query(history);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_DOUBLE_EQ(kept[0].EffectiveGrade("AATCC TM124"), 2.5);
  EXPECT_EQ(kept[0].overrides.size(), 1u);
  EXPECT_THROW(store->AddRegrade(Measurement(9999, 1, 1, "")), Error);
}

TEST(StoreV2, TriplicateTestGrowsToThreeSpecimens) {
  auto store = ResultsStore::Open(FreshPath("triplicate.sqlite"));
  store->AddTest({0, "T-9", "AATCC TM124", "", {}});
  std::vector<std::int64_t> ids;
  for (const char* code : {"T-9-1", "T-9-2", "T-9-3"}) {
    ids.push_back(Specimen(*store, code));
    store->AddSpecimenToTest("T-9", ids.back());
    store->AddMeasurement(Measurement(Capture(*store, ids.back()), 3.0, 3.0, "2026-04-01T00:00:00Z"));
  }
  EXPECT_THROW(store->AddSpecimenToTest("T-9", ids[0]), Error);          // already in it
  EXPECT_THROW(store->AddSpecimenToTest("T-9", Specimen(*store, "X")), Error);  // a fourth
  EXPECT_THROW(store->AddSpecimenToTest("NOPE", ids[0]), Error);
  EXPECT_EQ(store->GetTest("T-9")->specimen_ids, ids);
  ASSERT_TRUE(store->TestOfSpecimen(ids[1]));
  EXPECT_EQ(store->TestOfSpecimen(ids[1])->code, "T-9");
  EXPECT_FALSE(store->TestOfSpecimen(store->FindSpecimen("X")->id));
  ResultQuery q;
  q.test_code = "T-9";
  const auto rows = store->Query(q);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) EXPECT_EQ(row.test_code, "T-9");
  q.test_code = "NOPE";
  EXPECT_TRUE(store->Query(q).empty());
}

TEST(StoreV2, TestQueryListsSpecimensInTheTestsOrder) {
  // Graded out of order (the third specimen first, the first one twice): a test's rows still
  // come in the test's specimen order, each specimen's captures oldest first.
  auto store = ResultsStore::Open(FreshPath("test_order.sqlite"));
  store->AddTest({0, "T-5", "AATCC TM124", "", {}});
  std::vector<std::int64_t> ids;
  for (const char* code : {"T-5-1", "T-5-2", "T-5-3"}) {
    ids.push_back(Specimen(*store, code));
    store->AddSpecimenToTest("T-5", ids.back());
  }
  store->AddMeasurement(Measurement(Capture(*store, ids[2]), 3.0, 3.0, "2026-04-01T08:00:00Z"));
  store->AddMeasurement(Measurement(Capture(*store, ids[0]), 3.5, 3.0, "2026-04-01T09:00:00Z"));
  store->AddMeasurement(Measurement(Capture(*store, ids[1]), 2.5, 3.0, "2026-04-01T10:00:00Z"));
  store->AddMeasurement(Measurement(Capture(*store, ids[0]), 4.0, 3.0, "2026-04-01T11:00:00Z"));
  store->AddMeasurement(Measurement(Capture(*store, Specimen(*store, "OTHER")), 1, 1, "2026-04-01T07:00:00Z"));
  ResultQuery q;
  q.test_code = "T-5";
  const auto rows = store->Query(q);
  std::vector<std::string> order;
  for (const auto& row : rows) order.push_back(row.specimen.code + "@" + row.measurement.created_utc.substr(11, 2));
  EXPECT_EQ(order, (std::vector<std::string>{"T-5-1@09", "T-5-1@11", "T-5-2@10", "T-5-3@08"}));
  // Other filters still apply with it.
  q.from_date = "2026-04-02";
  EXPECT_TRUE(store->Query(q).empty());
}

TEST(StoreV2, RepeatabilityStudyGroupsCapturesOfOneSpecimen) {
  auto store = ResultsStore::Open(FreshPath("study.sqlite"));
  const std::int64_t specimen = Specimen(*store, "REP-1");
  for (int i = 0; i < 4; ++i) {
    store->AddMeasurement(Measurement(Capture(*store, specimen, "STUDY-1"), 3.0 + 0.1 * i, 3.0, "2026-05-01T00:00:00Z"));
  }
  store->AddMeasurement(Measurement(Capture(*store, specimen), 1.0, 1.0, "2026-05-01T00:00:00Z"));
  ResultQuery q;
  q.study = "STUDY-1";
  const auto rows = store->Query(q);
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) EXPECT_EQ(row.capture.study, "STUDY-1");
  q.study.clear();
  q.specimen_code = "REP-1";
  EXPECT_EQ(store->Query(q).size(), 5u);
}

// More rows than one batch of ids, with re-grades, overrides and NaN features: Query's rows are
// exactly what the per-capture reads give.
TEST(StoreV2, BatchedQueryMatchesPerCaptureReads) {
  auto store = ResultsStore::Open(FreshPath("batched.sqlite"));
  std::map<std::int64_t, std::vector<std::int64_t>> grade_overrides;  // measurement -> override ids
  for (int i = 0; i < 450; ++i) {
    const std::int64_t capture = Capture(*store, Specimen(*store, "B" + std::to_string(i), i % 3 ? "A" : "B"));
    const std::int64_t m = store->AddMeasurement(Measurement(capture, 1 + (i % 9) * 0.5, 1 + (i % 5), "2026-06-01T00:00:00Z"));
    if (i % 7 == 0) {
      const auto grades = store->MeasurementsOfCapture(capture)[0].grades;
      grade_overrides[m].push_back(store->OverrideGrade(grades[1].id, 2.0, "bob", "edge curl"));
      grade_overrides[m].push_back(store->OverrideGrade(grades[0].id, 4.0, "ann", "second look"));
    }
    if (i % 11 == 0) store->AddRegrade(Measurement(capture, 5.0, 5.0, "2026-06-02T00:00:00Z"));
  }
  for (const bool latest_only : {true, false}) {
    ResultQuery q;
    q.latest_only = latest_only;
    const auto rows = store->Query(q);
    EXPECT_EQ(rows.size(), latest_only ? 450u : 450u + 41u);
    for (const ResultRow& row : rows) {
      const auto all = store->MeasurementsOfCapture(row.capture.id);
      const MeasurementRecord* expected = nullptr;
      for (const auto& m : all) {
        if (m.id == row.measurement.id) expected = &m;
      }
      ASSERT_NE(expected, nullptr);
      EXPECT_EQ(row.measurement.capture_id, expected->capture_id);
      EXPECT_EQ(row.measurement.result_json, expected->result_json);
      EXPECT_EQ(row.measurement.regrade_of, expected->regrade_of);
      ASSERT_EQ(row.measurement.grades.size(), 2u);
      for (std::size_t g = 0; g < 2; ++g) {
        EXPECT_EQ(row.measurement.grades[g].id, expected->grades[g].id);
        EXPECT_EQ(row.measurement.grades[g].standard, expected->grades[g].standard);
        EXPECT_DOUBLE_EQ(row.measurement.grades[g].value, expected->grades[g].value);
        EXPECT_EQ(row.measurement.grades[g].continuous_score.has_value(),
                  expected->grades[g].continuous_score.has_value());
      }
      ASSERT_EQ(row.measurement.features.size(), 3u);
      EXPECT_DOUBLE_EQ(row.measurement.features.at("wrinkle.amplitude_mm"),
                       expected->features.at("wrinkle.amplitude_mm"));
      EXPECT_TRUE(std::isnan(row.measurement.features.at("pilling.missing")));
      std::vector<std::int64_t> override_ids;
      for (const auto& o : row.overrides) override_ids.push_back(o.id);
      const auto it = grade_overrides.find(row.measurement.id);
      EXPECT_EQ(override_ids, it == grade_overrides.end() ? std::vector<std::int64_t>{} : it->second);
      if (it != grade_overrides.end()) {
        EXPECT_DOUBLE_EQ(row.EffectiveGrade("AATCC TM124"), 4.0);
        EXPECT_DOUBLE_EQ(row.EffectiveGrade("ASTM D3512"), 2.0);
      }
    }
  }
  ResultQuery lot;
  lot.lot = "B";
  EXPECT_EQ(store->Query(lot).size(), 150u);
}

}  // namespace fabricqa
