#pragma once
// What the results store keeps. Plain records; ids are SQLite rowids (0 = not stored yet).
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fabricqa {

struct SpecimenRecord {
  std::int64_t id = 0;
  std::string code;  // the lab's specimen ID (barcode); unique
  std::string lot, description, fibre_content, construction, colour;
  std::string test_method;  // "AATCC TM124", "ASTM D3512", "ASTM D4970", "ISO 12945"
  std::string cycles;       // wash or abrasion cycles, as the lab writes them
  std::string operator_name;
  std::string created_utc;
};

struct CalibrationRecord {
  std::string id;
  std::string created_utc;
  std::string file_path;
  std::string yaml;  // the whole calib.yaml, so a record stays meaningful if the file moves
  double rms_px = -1;
  double baseline_mm = 0;
  std::string left_serial, right_serial;
};

struct CaptureRecord {
  std::int64_t id = 0;
  std::int64_t specimen_id = 0;
  std::string captured_utc;
  std::string left_path, right_path;
  std::string left_sha256, right_sha256;
  std::string calibration_id;  // may be empty for imported pairs
  std::string sidecar_json;
  bool complete = true;
  std::string study;  // the repeatability study this capture is a repetition of; empty = none
};

struct GradeRecord {
  std::int64_t id = 0;
  std::string standard;  // "AATCC TM124", "ASTM D3512", "Cotton Inc. fuzzing" ...
  double value = 0;
  std::optional<double> continuous_score;
  std::string model_id;
};

struct MeasurementRecord {
  std::int64_t id = 0;
  std::int64_t capture_id = 0;
  std::string created_utc;
  std::string software_version;
  double valid_fraction = 0;
  std::string result_json;  // result.json as written for the capture
  std::map<std::string, double> features;  // flat, e.g. "wrinkle.amplitude_mm"
  std::vector<GradeRecord> grades;
  std::int64_t regrade_of = 0;  // the measurement of the same capture this one re-graded; 0 = first
};

struct OverrideRecord {
  std::int64_t id = 0;
  std::int64_t grade_id = 0;
  std::string who, when_utc;
  double old_value = 0, new_value = 0;
  std::string reason;
};

struct ModelRecord {
  std::string id;    // e.g. "smoothness_tm124_v1"
  std::string kind;  // "smoothness", "pilling"
  std::string version;
  std::string file_path;
  std::string created_utc;
  bool active = false;
};

struct TestRecord {
  std::int64_t id = 0;
  std::string code;
  std::string test_method;
  std::string created_utc;
  std::vector<std::int64_t> specimen_ids;  // usually three (triplicate)
};

// The AATCC and ASTM methods grade three specimens per test.
inline constexpr std::size_t kSpecimensPerTest = 3;

// One graded specimen as history and reports show it.
struct ResultRow {
  SpecimenRecord specimen;
  CaptureRecord capture;
  MeasurementRecord measurement;
  std::vector<OverrideRecord> overrides;  // oldest first
  std::string test_code;                  // the test (triplicate) the specimen belongs to, if any
  // The grade a report shows: the newest override's value, else the measured one.
  double EffectiveGrade(const std::string& standard) const;
};

struct ResultQuery {
  std::string from_date, to_date;  // ISO 8601 dates (inclusive), empty = open
  std::string lot, specimen_code, test_method;
  std::string test_code;  // only the specimens of this test
  std::string study;      // only the captures of this repeatability study
  // grade_min / grade_max bound the effective grade of the first of the row's grades whose standard
  // is one of grade_standards (e.g. the three pilling standards, or the fuzzing scale's, which no
  // specimen has as its test method); empty: test_method's standard, or the row's first grade.
  std::optional<double> grade_min, grade_max;
  std::vector<std::string> grade_standards;
  bool latest_only = true;  // only each capture's newest measurement (re-grades keep the old)
};

}  // namespace fabricqa
