#pragma once
// Schema migrations, applied in order; schema_version records the last one applied. A migration
// is never edited once released: new columns and tables come as new migrations.
#include <array>

namespace fabricqa {

inline constexpr std::array<const char*, 2> kMigrations = {
    // 1: the initial schema.
    R"sql(
CREATE TABLE specimens (
  id INTEGER PRIMARY KEY,
  code TEXT NOT NULL UNIQUE,
  lot TEXT NOT NULL DEFAULT '',
  description TEXT NOT NULL DEFAULT '',
  fibre_content TEXT NOT NULL DEFAULT '',
  construction TEXT NOT NULL DEFAULT '',
  colour TEXT NOT NULL DEFAULT '',
  test_method TEXT NOT NULL DEFAULT '',
  cycles TEXT NOT NULL DEFAULT '',
  operator_name TEXT NOT NULL DEFAULT '',
  created_utc TEXT NOT NULL
);
CREATE INDEX specimens_lot ON specimens(lot);
CREATE TABLE tests (
  id INTEGER PRIMARY KEY,
  code TEXT NOT NULL UNIQUE,
  test_method TEXT NOT NULL DEFAULT '',
  created_utc TEXT NOT NULL
);
CREATE TABLE test_specimens (
  test_id INTEGER NOT NULL REFERENCES tests(id) ON DELETE CASCADE,
  specimen_id INTEGER NOT NULL REFERENCES specimens(id),
  position INTEGER NOT NULL,
  PRIMARY KEY (test_id, specimen_id)
);
CREATE TABLE calibrations (
  id TEXT PRIMARY KEY,
  created_utc TEXT NOT NULL,
  file_path TEXT NOT NULL DEFAULT '',
  yaml TEXT NOT NULL DEFAULT '',
  rms_px REAL,
  baseline_mm REAL,
  left_serial TEXT NOT NULL DEFAULT '',
  right_serial TEXT NOT NULL DEFAULT ''
);
CREATE TABLE captures (
  id INTEGER PRIMARY KEY,
  specimen_id INTEGER NOT NULL REFERENCES specimens(id),
  captured_utc TEXT NOT NULL,
  left_path TEXT NOT NULL,
  right_path TEXT NOT NULL,
  left_sha256 TEXT NOT NULL,
  right_sha256 TEXT NOT NULL,
  calibration_id TEXT REFERENCES calibrations(id),
  sidecar_json TEXT NOT NULL DEFAULT '',
  complete INTEGER NOT NULL DEFAULT 1
);
CREATE INDEX captures_specimen ON captures(specimen_id);
CREATE TABLE measurements (
  id INTEGER PRIMARY KEY,
  capture_id INTEGER NOT NULL REFERENCES captures(id),
  created_utc TEXT NOT NULL,
  software_version TEXT NOT NULL,
  valid_fraction REAL NOT NULL,
  result_json TEXT NOT NULL
);
CREATE INDEX measurements_capture ON measurements(capture_id);
CREATE INDEX measurements_created ON measurements(created_utc);
CREATE TABLE measurement_features (
  measurement_id INTEGER NOT NULL REFERENCES measurements(id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  value REAL,
  PRIMARY KEY (measurement_id, name)
);
CREATE TABLE models (
  id TEXT PRIMARY KEY,
  kind TEXT NOT NULL,
  version TEXT NOT NULL,
  file_path TEXT NOT NULL,
  created_utc TEXT NOT NULL,
  active INTEGER NOT NULL DEFAULT 0
);
CREATE TABLE grades (
  id INTEGER PRIMARY KEY,
  measurement_id INTEGER NOT NULL REFERENCES measurements(id) ON DELETE CASCADE,
  standard TEXT NOT NULL,
  value REAL NOT NULL,
  continuous_score REAL,
  model_id TEXT NOT NULL DEFAULT ''
);
CREATE INDEX grades_measurement ON grades(measurement_id);
CREATE TABLE overrides (
  id INTEGER PRIMARY KEY,
  grade_id INTEGER NOT NULL REFERENCES grades(id),
  who TEXT NOT NULL CHECK (length(who) > 0),
  when_utc TEXT NOT NULL,
  old_value REAL NOT NULL,
  new_value REAL NOT NULL,
  reason TEXT NOT NULL CHECK (length(reason) > 0)
);
CREATE INDEX overrides_grade ON overrides(grade_id);
)sql",
    // 2: re-grades name the measurement they re-graded; captures can be repetitions of a
    // repeatability study; a specimen's test is looked up by specimen.
    R"sql(
ALTER TABLE measurements ADD COLUMN regrade_of INTEGER REFERENCES measurements(id);
ALTER TABLE captures ADD COLUMN study TEXT NOT NULL DEFAULT '';
CREATE INDEX captures_study ON captures(study);
CREATE INDEX test_specimens_specimen ON test_specimens(specimen_id);
)sql",
};

}  // namespace fabricqa
