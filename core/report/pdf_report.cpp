#include "core/report/pdf_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/common/pdf_document.h"
#include "core/common/version.h"
#include "core/report/repeatability.h"
#include "core/report/result_fields.h"

namespace fabricqa {

void ReportOptions::Check() const {
  CheckOption(paper == "A4" || paper == "Letter", "paper", "A4 or Letter");
  CheckOption(!lab_name.empty(), "lab_name", "non-empty");
}

void ReportOptions::Describe(OptionSet& set) {
  set.Add("lab_name", &lab_name, "laboratory name printed on reports");
  set.Add("lab_address", &lab_address, "laboratory address printed on reports");
  set.Add("logo", &logo_path, "laboratory logo (PNG or JPEG) printed on reports");
  set.Add("report_number", &report_number, "report number (empty: from the date and specimen)");
  set.Add("paper", &paper, "paper size", {"A4", "Letter"});
  set.Add("conditions", &conditions, "conditioning statement printed on reports");
}

namespace {

constexpr double kMargin = 48;

std::string Fmt(std::optional<double> v, int decimals, const std::string& unit = {}) {
  if (!v || !std::isfinite(*v)) return "-";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, *v);
  return std::string(buffer) + (unit.empty() ? "" : " " + unit);
}

// The fuzzing scale's full name does not fit a table column.
std::string StandardLabel(const std::string& standard) {
  return IsFuzzingStandard(standard) ? "Cotton Inc. fuzzing" : standard;
}

std::string GradeText(double v) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, v == std::floor(v) ? "%.0f" : "%.1f", v);
  return buffer;
}

class Layout {
 public:
  Layout(PdfDocument& pdf, const ReportOptions& options, std::string title, std::string number)
      : pdf_(pdf), options_(options), title_(std::move(title)), number_(std::move(number)) {
    NewPage();
  }

  double width() const { return pdf_.page_size().width_pt - 2 * kMargin; }
  double y = 0;

  void NewPage() {
    pdf_.NewPage(options_.paper == "Letter" ? PdfPageSize::Letter() : PdfPageSize::A4());
    ++page_;
    double x = kMargin;
    if (!options_.logo_path.empty()) {
      const cv::Mat logo = cv::imread(options_.logo_path, cv::IMREAD_COLOR);
      if (!logo.empty()) {
        const double h = 36, w = h * logo.cols / logo.rows;
        pdf_.Image(logo, kMargin, 36, w, h);
        x += w + 10;
      }
    }
    pdf_.Text(x, 52, options_.lab_name, 14, PdfFont::kBold);
    if (!options_.lab_address.empty()) pdf_.Text(x, 66, options_.lab_address, 8);
    const std::string right = "Report " + number_ + "   page " + std::to_string(page_);
    pdf_.Text(kMargin + width() - pdf_.TextWidth(right, 8), 52, right, 8);
    pdf_.SetStrokeColor(0.2, 0.3, 0.5);
    pdf_.SetLineWidth(1.2);
    pdf_.Line(kMargin, 78, kMargin + width(), 78);
    pdf_.SetStrokeColor(0, 0, 0);
    pdf_.SetLineWidth(0.5);
    pdf_.Text(kMargin, 98, title_, 13, PdfFont::kBold);
    y = 116;
  }

  void Need(double height) {
    if (y + height > pdf_.page_size().height_pt - 60) NewPage();
  }

  void Heading(const std::string& text) {
    Need(40);
    y += 8;
    pdf_.SetFillColor(0.9, 0.92, 0.96);
    pdf_.Rect(kMargin, y - 11, width(), 15, true, false);
    pdf_.SetFillColor(0, 0, 0);
    pdf_.Text(kMargin + 4, y, text, 10, PdfFont::kBold);
    y += 16;
  }

  // Label / value pairs in two columns.
  void Fields(const std::vector<std::pair<std::string, std::string>>& fields) {
    const double col = width() / 2;
    for (std::size_t i = 0; i < fields.size(); i += 2) {
      Need(14);
      for (std::size_t j = 0; j < 2 && i + j < fields.size(); ++j) {
        const double x = kMargin + j * col;
        pdf_.Text(x, y, fields[i + j].first, 8.5, PdfFont::kBold);
        std::string value = fields[i + j].second.empty() ? "-" : fields[i + j].second;
        while (value.size() > 1 && pdf_.TextWidth(value, 8.5) > col - 116) value.pop_back();
        pdf_.Text(x + 110, y, value, 8.5);
      }
      y += 13;
    }
  }

  void Table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
             const std::vector<double>& fractions, double size = 8) {
    std::vector<double> xs{kMargin};
    for (double f : fractions) xs.push_back(xs.back() + f * width());
    auto row_out = [&](const std::vector<std::string>& cells, PdfFont font) {
      Need(size + 6);
      for (std::size_t i = 0; i < cells.size() && i < fractions.size(); ++i) {
        std::string text = cells[i];
        const double room = fractions[i] * width() - 4;
        while (text.size() > 1 && pdf_.TextWidth(text, size, font) > room) text.pop_back();
        pdf_.Text(xs[i] + 2, y, text, size, font);
      }
      y += size + 4;
    };
    row_out(header, PdfFont::kBold);
    pdf_.Line(kMargin, y - size - 1, kMargin + width(), y - size - 1);
    for (const auto& r : rows) row_out(r, PdfFont::kRegular);
    y += 4;
  }

  void Text(const std::string& text, double size = 8.5) {
    Need(size * 3);
    y = pdf_.Paragraph(kMargin, y, width(), text, size);
  }

  // Images side by side with captions; each keeps its aspect ratio in a cell of equal width.
  void Images(const std::vector<std::pair<std::string, cv::Mat>>& images) {
    if (images.empty()) return;
    const int per_row = 3;
    const double gap = 10, cell = (width() - gap * (per_row - 1)) / per_row;
    for (std::size_t i = 0; i < images.size(); i += per_row) {
      double row_height = 0;
      for (std::size_t j = i; j < std::min(images.size(), i + per_row); ++j) {
        row_height = std::max(row_height, cell * images[j].second.rows / images[j].second.cols);
      }
      Need(row_height + 20);
      for (std::size_t j = i; j < std::min(images.size(), i + per_row); ++j) {
        const cv::Mat& im = images[j].second;
        const double x = kMargin + (j - i) * (cell + gap);
        const double h = cell * im.rows / im.cols;
        pdf_.Image(im, x, y, cell, h, 85);
        pdf_.Text(x, y + h + 10, images[j].first, 7.5, PdfFont::kOblique);
      }
      y += row_height + 30;
    }
  }

  void Histogram(const std::string& title, const std::vector<double>& edges, const std::vector<double>& counts,
                 double x, double top, double w, double h) {
    pdf_.Text(x, top, title, 8, PdfFont::kBold);
    const double base = top + 8 + h;
    pdf_.Line(x, base, x + w, base);
    double max_count = 0;
    for (double c : counts) max_count = std::max(max_count, c);
    if (counts.empty() || max_count <= 0) {
      pdf_.Text(x + 4, base - h / 2, "no data", 7.5, PdfFont::kOblique);
      return;
    }
    const double bar = w / counts.size();
    pdf_.SetFillColor(0.25, 0.45, 0.7);
    for (std::size_t i = 0; i < counts.size(); ++i) {
      const double bh = h * counts[i] / max_count;
      pdf_.Rect(x + i * bar + 0.5, base - bh, bar - 1, bh, true, false);
    }
    pdf_.SetFillColor(0, 0, 0);
    if (edges.size() == counts.size() + 1) {
      pdf_.Text(x, base + 9, Fmt(edges.front(), 2), 6.5);
      const std::string last = Fmt(edges.back(), 2);
      pdf_.Text(x + w - pdf_.TextWidth(last, 6.5), base + 9, last, 6.5);
    }
  }

  void Signatures() {
    Need(70);
    y += 30;
    const double w = (width() - 40) / 3;
    for (int i = 0; i < 3; ++i) {
      const double x = kMargin + i * (w + 20);
      pdf_.Line(x, y, x + w, y);
      pdf_.Text(x, y + 10, i == 0 ? "Tested by" : i == 1 ? "Reviewed / approved by" : "Date", 8);
    }
    y += 24;
  }

  PdfDocument& pdf() { return pdf_; }

 private:
  PdfDocument& pdf_;
  const ReportOptions& options_;
  std::string title_, number_;
  int page_ = 0;
};

cv::Mat LoadReportImage(const std::string& path) {
  if (path.empty() || !std::filesystem::exists(path)) return {};
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (image.empty()) return {};
  // Reports need ~150 dpi at a third of the page: 800 px across is plenty.
  if (image.cols > 800) cv::resize(image, image, {}, 800.0 / image.cols, 800.0 / image.cols, cv::INTER_AREA);
  return image;
}

std::vector<double> Numbers(const Json* array) {
  std::vector<double> out;
  if (!array || !array->is_array()) return out;
  for (const Json& v : array->AsArray()) out.push_back(v.is_number() ? v.AsDouble() : 0.0);
  return out;
}

std::string DefaultNumber(const std::vector<ResultRow>& rows) {
  std::string date = UtcNowIso8601().substr(0, 10);
  date.erase(std::remove(date.begin(), date.end(), '-'), date.end());
  return "FQA-" + date + (rows.empty() ? std::string() : "-" + rows.front().specimen.code);
}

std::string StandardTitle(const std::string& method) {
  if (method == "AATCC TM124") return "Smoothness Appearance of Fabrics after Repeated Home Laundering";
  if (method == "ASTM D3512") return "Pilling Resistance and Other Related Surface Changes (Random Tumble)";
  if (method == "ASTM D4970") return "Pilling Resistance and Other Related Surface Changes (Martindale)";
  if (method == "ISO 12945") return "Surface Fuzzing and Pilling";
  return "Fabric Surface Appearance";
}

}  // namespace

void WriteSpecimenReport(const std::string& path, const std::vector<ResultRow>& specimens,
                         const std::optional<ReportCalibration>& calibration, const ReportOptions& options) {
  options.Check();
  if (specimens.empty()) ThrowBadInput("no specimen to report on for '" + path + "'");
  const ResultRow& first = specimens.front();
  PdfDocument pdf("FabricQA test report " + first.specimen.code);
  const std::string number = options.report_number.empty() ? DefaultNumber(specimens) : options.report_number;
  Layout L(pdf, options, "Test Report: " + StandardTitle(first.specimen.test_method), number);

  L.Heading("Report");
  L.Fields({{"Report number", number},
            {"Report date", UtcNowIso8601().substr(0, 10)},
            {"Test method", first.specimen.test_method},
            {"Cycles", first.specimen.cycles},
            {"Specimens", std::to_string(specimens.size())},
            {"Captured", first.capture.captured_utc.substr(0, 16)}});
  L.Heading("Specimen");
  L.Fields({{"Specimen ID", first.specimen.code},
            {"Lot", first.specimen.lot},
            {"Description", first.specimen.description},
            {"Fibre content", first.specimen.fibre_content},
            {"Construction", first.specimen.construction},
            {"Colour", first.specimen.colour},
            {"Operator", first.specimen.operator_name}});
  L.Text(options.conditions);

  L.Heading("Grades");
  std::vector<std::vector<std::string>> grade_rows;
  std::map<std::string, std::vector<double>> per_standard;
  for (const ResultRow& row : specimens) {
    const Json result = ParseStoredResult(row);
    for (const std::string& standard :
         {std::string(kSmoothnessStandard), PillingStandardOf(row), std::string(kFuzzingStandard)}) {
      const bool fuzz = IsFuzzingStandard(standard);
      const GradeView g = fuzz ? FuzzingGradeOf(row) : GradeOf(row, standard);
      if (!g.present) continue;
      auto text = [fuzz](double v) { return fuzz ? FuzzingGradeText(v) : GradeText(v); };
      std::string observers;
      if (const Json* ratings = result.Find("observer_ratings")) {
        for (double r : Numbers(ratings->Find(standard))) observers += (observers.empty() ? "" : ", ") + GradeText(r);
      }
      per_standard[standard].push_back(g.effective);
      grade_rows.push_back({row.specimen.code, StandardLabel(standard), text(g.measured), g.score ? Fmt(*g.score, 2) : "-",
                            observers.empty() ? "-" : observers, text(g.effective),
                            g.override_reason.empty() ? "" : g.override_who + ": " + g.override_reason});
    }
  }
  L.Table({"Specimen", "Standard", "Measured", "Score", "Observers", "Reported", "Override"}, grade_rows,
          {0.12, 0.19, 0.09, 0.07, 0.13, 0.09, 0.31});
  // Right under the grades they qualify (e.g. graded at a resolution too coarse for the fabric).
  for (const ResultRow& row : specimens) {
    for (const std::string& warning : ResultWarnings(ParseStoredResult(row))) {
      L.Text("WARNING, specimen " + row.specimen.code + ": " + warning, 9);
    }
  }
  if (specimens.size() > 1) {
    std::vector<std::vector<std::string>> test_rows;
    for (const auto& [standard, values] : per_standard) {
      double sum = 0;
      for (double v : values) sum += v;
      const double mean = sum / values.size();
      const double reported = ReportedTestGrade(standard, values);
      test_rows.push_back({StandardLabel(standard), std::to_string(values.size()), Fmt(mean, 2),
                           IsFuzzingStandard(standard) ? FuzzingGradeText(reported) : Fmt(reported, 1)});
    }
    L.Table({"Test grade", "Specimens", "Average", "Reported"}, test_rows, {0.3, 0.2, 0.2, 0.3}, 9);
  }

  for (const ResultRow& row : specimens) {
    const Json result = ParseStoredResult(row);
    L.Heading("Measurements - specimen " + row.specimen.code);
    L.Table({"Feature", "Value", "Feature", "Value"},
            {{"Wrinkle amplitude", Fmt(ResultNumber(result, "wrinkle.amplitude_mm"), 3, "mm"), "Rq (roughness)",
              Fmt(ResultNumber(result, "pilling.Rq_mm"), 4, "mm")},
             {"Wrinkle sharpness", Fmt(ResultNumber(result, "wrinkle.sharpness"), 3), "Sk (skewness)",
              Fmt(ResultNumber(result, "pilling.Sk"), 3)},
             {"Wrinkle density", Fmt(ResultNumber(result, "wrinkle.density_mm_per_cm2"), 3, "mm/cm2"),
              "tp (bearing ratio)", Fmt(ResultNumber(result, "pilling.tp"), 3)},
             {"Specimen area", Fmt(ResultNumber(result, "specimen_area_cm2"), 1, "cm2"), "Np (clusters)",
              Fmt(ResultNumber(result, "pilling.Np"), 0)},
             {"Valid surface", Fmt(row.measurement.valid_fraction * 100, 1, "%"), "Sa (cluster area)",
              Fmt(ResultNumber(result, "pilling.Sa_mm2"), 1, "mm2")},
             {"", "", "Ha (mean cluster height)", Fmt(ResultNumber(result, "pilling.Ha_mm"), 3, "mm")}},
            {0.25, 0.25, 0.25, 0.25});
    std::vector<std::pair<std::string, cv::Mat>> images;
    for (const auto& [key, caption] : std::vector<std::pair<std::string, std::string>>{
             {"photo", "Photo (left camera)"}, {"range_map", "Range map"}, {"render_3d", "3D surface"},
             {"wrinkle_map", "Wrinkle map (ridges red, valleys blue)"}, {"pill_map", "Pill map"}}) {
      cv::Mat im = LoadReportImage(ResultText(result, "artifacts." + key));
      if (!im.empty()) images.emplace_back(caption, im);
    }
    L.Images(images);
    if (const Json* histograms = result.Find("histograms")) {
      L.Need(110);
      const double w = (L.width() - 30) / 3;
      int column = 0;
      for (const auto& [key, title] : std::vector<std::pair<std::string, std::string>>{
               {"wrinkle_amplitude_mm", "Wrinkle amplitude (mm)"},
               {"wrinkle_sharpness", "Wrinkle sharpness"},
               {"pill_height_mm", "Pill height (mm)"}}) {
        const Json* h = histograms->Find(key);
        L.Histogram(title, Numbers(h ? h->Find("edges") : nullptr), Numbers(h ? h->Find("counts") : nullptr),
                    kMargin + column * (w + 15), L.y, w, 60);
        ++column;
      }
      L.y += 95;
    }
  }

  L.Heading("Traceability");
  std::string models;
  for (const GradeRecord& g : first.measurement.grades) models += (models.empty() ? "" : ", ") + g.model_id;
  L.Fields({{"Calibration", calibration ? calibration->id : first.capture.calibration_id},
            {"Calibrated", calibration ? calibration->created_utc.substr(0, 10) : ""},
            {"Calibration RMS", calibration && calibration->rms_px >= 0 ? Fmt(calibration->rms_px, 3, "px") : ""},
            {"Software", std::string("FabricQA ") + kVersion + " (" + kGitRevision + ")"},
            {"Grade models", models},
            {"Measured with", first.measurement.software_version},
            {"Left image SHA-256", first.capture.left_sha256.substr(0, 32)},
            {"Right image SHA-256", first.capture.right_sha256.substr(0, 32)}});
  L.Signatures();
  pdf.Save(path);
}

void WriteSummaryReport(const std::string& path, const std::vector<ResultRow>& rows,
                        const std::string& selection_description, const ReportOptions& options) {
  options.Check();
  if (rows.empty()) {
    ThrowBadInput("no graded specimens match " + selection_description + "; nothing to report (widen the date range or check the lot)");
  }
  PdfDocument pdf("FabricQA summary report");
  const std::string number = options.report_number.empty() ? DefaultNumber({}) + "-summary" : options.report_number;
  Layout L(pdf, options, "Summary Report", number);
  L.Heading("Selection");
  L.Fields({{"Selection", selection_description},
            {"Report date", UtcNowIso8601().substr(0, 10)},
            {"Specimens", std::to_string(rows.size())},
            {"Software", std::string("FabricQA ") + kVersion}});
  L.Heading("Specimens");
  std::vector<std::vector<std::string>> table;
  std::map<std::string, std::vector<double>> lot_smooth, lot_pill;
  std::map<std::string, int> grade_counts;
  for (const ResultRow& row : rows) {
    const Json result = ParseStoredResult(row);
    const GradeView s = GradeOf(row, kSmoothnessStandard), p = GradeOf(row, PillingStandardOf(row));
    const GradeView f = FuzzingGradeOf(row);
    if (s.present) lot_smooth[row.specimen.lot].push_back(s.effective);
    if (p.present) lot_pill[row.specimen.lot].push_back(p.effective);
    if (s.present) ++grade_counts["SA-" + GradeText(s.effective)];
    if (p.present) ++grade_counts["pilling " + GradeText(p.effective)];
    table.push_back({row.measurement.created_utc.substr(0, 10), row.specimen.code, row.specimen.lot,
                     row.specimen.test_method, s.present ? GradeText(s.effective) + (s.override_reason.empty() ? "" : "*") : "-",
                     p.present ? GradeText(p.effective) + (p.override_reason.empty() ? "" : "*") : "-",
                     f.present ? FuzzingGradeText(f.effective) + (f.override_reason.empty() ? "" : "*") : "-",
                     Fmt(ResultNumber(result, "wrinkle.amplitude_mm"), 2), Fmt(ResultNumber(result, "pilling.Np"), 0)});
  }
  L.Table({"Date", "Specimen", "Lot", "Method", "SA grade", "Pilling", "Fuzzing", "Ampl. mm", "Np"}, table,
          {0.11, 0.15, 0.11, 0.14, 0.1, 0.1, 0.1, 0.1, 0.09});
  L.Text("* grade overridden by an operator; the reason is in the specimen's report and the audit log.", 7.5);
  L.Heading("Per lot");
  std::vector<std::vector<std::string>> lots;
  std::map<std::string, bool> lot_names;
  for (const auto& [lot, v] : lot_smooth) lot_names[lot] = true;
  for (const auto& [lot, v] : lot_pill) lot_names[lot] = true;
  auto mean = [](const std::vector<double>& v) -> std::optional<double> {
    if (v.empty()) return std::nullopt;
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
  };
  for (const auto& [lot, unused] : lot_names) {
    (void)unused;
    const auto ms = mean(lot_smooth[lot]), mp = mean(lot_pill[lot]);
    lots.push_back({lot.empty() ? "(no lot)" : lot, std::to_string(std::max(lot_smooth[lot].size(), lot_pill[lot].size())),
                    ms ? Fmt(*ms, 2) : "-", mp ? Fmt(*mp, 2) : "-"});
  }
  L.Table({"Lot", "Specimens", "Mean SA grade", "Mean pilling grade"}, lots, {0.3, 0.2, 0.25, 0.25});
  L.Heading("Grade distribution");
  std::vector<std::vector<std::string>> counts;
  for (const auto& [grade, n] : grade_counts) counts.push_back({grade, std::to_string(n)});
  L.Table({"Grade", "Specimens"}, counts, {0.5, 0.5});
  L.Signatures();
  pdf.Save(path);
}

void WriteRepeatabilityReport(const std::string& path, const RepeatabilityStudy& study,
                              const std::vector<ResultRow>& rows, const ReportOptions& options) {
  options.Check();
  if (rows.empty()) ThrowBadInput("no repetitions to report on for '" + path + "'");
  const ResultRow& first = rows.front();
  PdfDocument pdf("FabricQA repeatability study " + study.specimen_code);
  const std::string number =
      options.report_number.empty() ? DefaultNumber(rows) + "-repeatability" : options.report_number;
  Layout L(pdf, options, "Repeatability Study (gauge R&R, repeatability part)", number);
  L.Heading("Study");
  L.Fields({{"Report number", number},
            {"Report date", UtcNowIso8601().substr(0, 10)},
            {"Specimen ID", first.specimen.code},
            {"Study", study.study},
            {"Test method", first.specimen.test_method},
            {"Repetitions", std::to_string(study.repetitions)},
            {"Lot", first.specimen.lot},
            {"Operator", first.specimen.operator_name}});
  L.Text("The same specimen was captured and graded once per repetition and placed on the table again "
         "between repetitions. sd: sample standard deviation (n - 1), the repeatability standard deviation of "
         "the instrument on this specimen; R/d2: the range-based estimate of the same (AIAG MSA); r = 2.8 sd: "
         "the repeatability limit (ISO 5725-2).");
  L.Heading("Repetitions");
  std::vector<std::vector<std::string>> reps;
  int index = 1;
  for (const ResultRow& row : rows) {
    const GradeView s = GradeOf(row, kSmoothnessStandard);
    const GradeView p = GradeOf(row, PillingStandardOf(row));
    const std::string pilling = p.present ? GradeText(p.effective) : "-";
    reps.push_back({std::to_string(index++), row.capture.captured_utc.substr(0, 19),
                    s.present ? GradeText(s.effective) : "-", s.score ? Fmt(*s.score, 2) : "-", pilling,
                    Fmt(row.measurement.valid_fraction, 3)});
  }
  L.Table({"#", "Captured (UTC)", "SA grade", "SA score", "Pilling", "Valid fraction"}, reps,
          {0.06, 0.3, 0.14, 0.14, 0.14, 0.22});
  auto table = [&](const std::vector<SpreadStats>& stats) {
    std::vector<std::vector<std::string>> out;
    for (const SpreadStats& s : stats) {
      out.push_back({s.name, std::to_string(s.n), Fmt(s.mean, 4), Fmt(s.sd, 4), Fmt(s.range, 4),
                     Fmt(s.cv_percent, 1), Fmt(s.sd_from_range, 4), Fmt(s.repeatability_limit, 4)});
    }
    L.Table({"Quantity", "n", "Mean", "sd", "Range", "CV %", "R/d2", "r"}, out,
            {0.32, 0.05, 0.1, 0.1, 0.1, 0.08, 0.1, 0.15}, 7.5);
  };
  L.Heading("Grades");
  table(study.grades);
  L.Heading("Features");
  table(study.features);
  L.Signatures();
  pdf.Save(path);
}

}  // namespace fabricqa
