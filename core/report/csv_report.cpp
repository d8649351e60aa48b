#include "core/report/csv_report.h"

#include <cmath>
#include <cstdio>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/report/result_fields.h"

namespace fabricqa {
namespace {

std::string Number(std::optional<double> v, int decimals) {
  if (!v || !std::isfinite(*v)) return {};
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, *v);
  return buffer;
}

}  // namespace

std::string CsvQuote(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

const std::vector<CsvColumn>& ResultCsvColumns() {
  static const std::vector<CsvColumn> columns = {
      {"specimen_id", "the lab's specimen ID"},
      {"lot", "lot"},
      {"description", "fabric description"},
      {"fibre_content", "fibre content"},
      {"construction", "fabric construction"},
      {"colour", "colour"},
      {"test_method", "AATCC TM124, ASTM D3512, ASTM D4970 or ISO 12945"},
      {"cycles", "wash or abrasion cycles"},
      {"operator", "operator who captured the specimen"},
      {"captured_utc", "capture time, ISO 8601 UTC"},
      {"measured_utc", "measurement time, ISO 8601 UTC"},
      {"calibration_id", "calibration used"},
      {"valid_fraction", "share of specimen pixels with a surface (0..1)"},
      {"specimen_area_cm2", "analysed specimen area (cm^2)"},
      {"wrinkle_amplitude_mm", "mean wrinkle amplitude (mm)"},
      {"wrinkle_sharpness", "mean wrinkle sharpness eta (0..1, low = sharp creases)"},
      {"wrinkle_density_mm_per_cm2", "wrinkle length per area (mm/cm^2)"},
      {"smoothness_grade_measured", "AATCC TM124 SA grade as measured (1..5)"},
      {"smoothness_score", "continuous smoothness score"},
      {"smoothness_grade", "AATCC TM124 SA grade reported (after any override)"},
      {"pilling_Rq_mm", "RMS roughness of the leveled surface (mm)"},
      {"pilling_Sk", "skewness of the leveled surface"},
      {"pilling_tp", "bearing ratio at the reference plane (0..1)"},
      {"pilling_Np", "number of fibre clusters"},
      {"pilling_Sa_mm2", "total fibre-cluster area (mm^2)"},
      {"pilling_Ha_mm", "mean cluster height above the reference plane (mm)"},
      {"pilling_grade_measured", "pilling grade as measured (5..1)"},
      {"pilling_grade", "pilling grade reported (after any override)"},
      {"override_reason", "reason of the newest grade override, empty if none"},
      {"override_by", "who made the newest grade override"},
      {"left_sha256", "SHA-256 of the left image"},
      {"right_sha256", "SHA-256 of the right image"},
      {"software_version", "FabricQA version that measured"},
      // Appended, so the columns before keep their positions.
      {"fuzzing_grade_measured", "Cotton Incorporated fuzzing grade as measured (6..1 = F6..F1), empty if not graded"},
      {"fuzzing_grade", "Cotton Incorporated fuzzing grade reported (after any override)"},
  };
  return columns;
}

std::vector<std::string> ResultCsvRow(const ResultRow& row) {
  const Json result = ParseStoredResult(row);
  const GradeView smooth = GradeOf(row, kSmoothnessStandard);
  const GradeView pill = GradeOf(row, PillingStandardOf(row));
  auto grade = [](const GradeView& g, bool effective) {
    return g.present ? Number(effective ? g.effective : g.measured, 1) : std::string();
  };
  const GradeView fuzz = FuzzingGradeOf(row);
  auto whole = [](const GradeView& g, bool effective) {
    return g.present ? Number(effective ? g.effective : g.measured, 0) : std::string();
  };
  std::string reason = !pill.override_reason.empty() ? pill.override_reason : smooth.override_reason;
  std::string who = !pill.override_who.empty() ? pill.override_who : smooth.override_who;
  if (reason.empty()) reason = fuzz.override_reason, who = fuzz.override_who;
  const SpecimenRecord& s = row.specimen;
  return {s.code, s.lot, s.description, s.fibre_content, s.construction, s.colour, s.test_method, s.cycles,
          s.operator_name, row.capture.captured_utc, row.measurement.created_utc, row.capture.calibration_id,
          Number(row.measurement.valid_fraction, 4), Number(ResultNumber(result, "specimen_area_cm2"), 2),
          Number(ResultNumber(result, "wrinkle.amplitude_mm"), 3), Number(ResultNumber(result, "wrinkle.sharpness"), 4),
          Number(ResultNumber(result, "wrinkle.density_mm_per_cm2"), 4), grade(smooth, false),
          smooth.score ? Number(*smooth.score, 3) : std::string(), grade(smooth, true),
          Number(ResultNumber(result, "pilling.Rq_mm"), 4), Number(ResultNumber(result, "pilling.Sk"), 3),
          Number(ResultNumber(result, "pilling.tp"), 4), Number(ResultNumber(result, "pilling.Np"), 0),
          Number(ResultNumber(result, "pilling.Sa_mm2"), 2), Number(ResultNumber(result, "pilling.Ha_mm"), 3),
          grade(pill, false), grade(pill, true), reason, who, row.capture.left_sha256, row.capture.right_sha256,
          row.measurement.software_version, whole(fuzz, false), whole(fuzz, true)};
}

std::string ResultsCsv(const std::vector<ResultRow>& rows) {
  std::string out;
  const auto& columns = ResultCsvColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i].name;
  out += "\r\n";
  for (const ResultRow& row : rows) {
    const auto fields = ResultCsvRow(row);
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + CsvQuote(fields[i]);
    out += "\r\n";
  }
  return out;
}

void WriteResultsCsv(const std::string& path, const std::vector<ResultRow>& rows) {
  WriteFileAtomically(path, ResultsCsv(rows));
}

std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, field_started = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      field_started = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      row.push_back(field);
      rows.push_back(row);
      row.clear();
      field.clear();
      field_started = false;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted) ThrowBadInput("CSV ends inside a quoted field");
  if (field_started || !row.empty()) {
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace fabricqa
