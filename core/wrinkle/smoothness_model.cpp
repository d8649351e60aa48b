#include "core/wrinkle/smoothness_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <opencv2/core.hpp>

#include "core/common/atomic_file.h"
#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/paths.h"

namespace fabricqa {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct LinearFit {
  double intercept = 0;
  std::vector<double> coefficients;
};

LinearFit SolveLeastSquares(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                            const std::vector<int>& rows) {
  const int p = x.empty() ? 0 : static_cast<int>(x[0].size());
  cv::Mat a(static_cast<int>(rows.size()), p + 1, CV_64F), b(static_cast<int>(rows.size()), 1, CV_64F);
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    a.at<double>(i, 0) = 1.0;
    for (int j = 0; j < p; ++j) a.at<double>(i, j + 1) = x[rows[i]][j];
    b.at<double>(i, 0) = y[rows[i]];
  }
  cv::Mat solution;
  cv::solve(a, b, solution, cv::DECOMP_SVD);
  LinearFit fit;
  fit.intercept = solution.at<double>(0, 0);
  for (int j = 0; j < p; ++j) fit.coefficients.push_back(solution.at<double>(j + 1, 0));
  return fit;
}

double Predict(const LinearFit& fit, const std::vector<double>& x) {
  double v = fit.intercept;
  for (std::size_t j = 0; j < x.size(); ++j) v += fit.coefficients[j] * x[j];
  return v;
}

double RSquared(const std::vector<double>& y, const std::vector<double>& predicted) {
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    ss_res += (y[i] - predicted[i]) * (y[i] - predicted[i]);
    ss_tot += (y[i] - mean) * (y[i] - mean);
  }
  return ss_tot > 0 ? 1.0 - ss_res / ss_tot : 0.0;
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n\"");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n\"");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

Json SpecimenJson(const SmoothnessSpecimen& s) {
  Json j = Json::MakeObject();
  j["id"] = s.id;
  j["amplitude_mm"] = s.features.amplitude_mm;
  j["sharpness"] = s.features.sharpness;
  j["density_mm_per_cm2"] = s.features.density_mm_per_cm2;
  j["ratings"] = s.ratings;
  return j;
}

double NumberOrNaN(const Json& j, const std::string& key) {
  const Json* v = j.Find(key);
  return v && v->is_number() ? v->AsDouble() : kNaN;
}

}  // namespace

SmoothnessFeatures SmoothnessFeaturesOf(const WrinkleResult& r) {
  SmoothnessFeatures f;
  f.amplitude_mm = r.amplitude_mm;
  f.sharpness = r.sharpness;
  f.density_mm_per_cm2 = r.density_mm_per_cm2;
  f.wrinkle_count = static_cast<int>(r.wrinkles.size());
  return f;
}

const std::vector<std::string>& SmoothnessFeatureNames() {
  static const std::vector<std::string> names{"amplitude_mm", "sharpness", "density_mm_per_cm2"};
  return names;
}

double SmoothnessFeatureValue(const SmoothnessFeatures& f, const std::string& name) {
  if (name == "amplitude_mm") return f.amplitude_mm;
  if (name == "sharpness") return f.sharpness;
  if (name == "density_mm_per_cm2") return f.density_mm_per_cm2;
  ThrowBadInput("unknown smoothness feature '" + name + "' (known: amplitude_mm, sharpness, density_mm_per_cm2)");
}

double SmoothnessSpecimen::MeanRating() const {
  if (ratings.empty()) return kNaN;
  double sum = 0;
  for (double r : ratings) sum += r;
  return sum / static_cast<double>(ratings.size());
}

double SmoothnessModel::Score(const SmoothnessFeatures& f) const {
  if (f.wrinkle_count == 0) return 5.0;
  double v = intercept;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const double x = SmoothnessFeatureValue(f, features[i]);
    if (!std::isfinite(x)) {
      ThrowMeasurement("the smoothness model '" + name + "' needs feature '" + features[i] +
                       "', which could not be measured on this specimen");
    }
    v += coefficients[i] * x;
  }
  return std::clamp(v, 1.0, 5.0);
}

double NearestReplicaGrade(double score) {
  static constexpr double kReplicas[] = {1, 2, 3, 3.5, 4, 5};
  double best = kReplicas[0];
  for (double r : kReplicas) {
    if (std::abs(score - r) < std::abs(score - best)) best = r;
  }
  return best;
}

SmoothnessGrade GradeSmoothness(const SmoothnessModel& model, const SmoothnessFeatures& features) {
  SmoothnessGrade g;
  g.score = model.Score(features);
  g.grade = NearestReplicaGrade(g.score);
  return g;
}

Json SmoothnessGradeJson(const SmoothnessModel& model, const SmoothnessGrade& grade) {
  Json j = Json::MakeObject();
  j["standard"] = model.standard;
  j["value"] = grade.grade;
  j["score"] = std::round(grade.score * 1000.0) / 1000.0;
  j["model"] = model.name;
  return j;
}

Json SmoothnessFitJson(const SmoothnessModel& m) {
  Json j = Json::MakeObject();
  j["name"] = m.name;
  j["features"] = m.features;
  j["intercept"] = m.intercept;
  j["coefficients"] = m.coefficients;
  j["specimen_count"] = m.fit.specimen_count;
  j["r2"] = m.fit.r2;
  j["rmse_grades"] = m.fit.rmse;
  j["loo_rmse_grades"] = m.fit.loo_rmse;
  j["loo_max_abs_error_grades"] = m.fit.loo_max_abs_error;
  Json per = Json::MakeObject();
  for (const auto& [name, r2] : m.fit.r2_per_feature) per[name] = r2;
  j["r2_per_feature"] = per;
  j["training_source"] = m.training_source;
  return j;
}

SmoothnessModel FitSmoothnessModel(const std::vector<SmoothnessSpecimen>& specimens,
                                   const std::vector<std::string>& features, const std::string& name,
                                   const std::string& training_source) {
  if (features.empty()) ThrowUsage("a smoothness model needs at least one feature");
  for (const auto& f : features) SmoothnessFeatureValue(SmoothnessFeatures{}, f);  // validates the name
  const int n = static_cast<int>(specimens.size());
  const int p = static_cast<int>(features.size());
  if (n < p + 2) {
    ThrowBadInput("fitting a smoothness model on " + std::to_string(p) + " feature(s) needs at least " +
                  std::to_string(p + 2) + " rated specimens (for a leave-one-out check); got " + std::to_string(n));
  }
  std::vector<std::vector<double>> x(n, std::vector<double>(p));
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i) {
    const SmoothnessSpecimen& s = specimens[i];
    if (s.ratings.empty()) ThrowBadInput("specimen '" + s.id + "' has no visual rating");
    for (double r : s.ratings) {
      if (!(r >= 1 && r <= 5)) {
        ThrowBadInput("specimen '" + s.id + "': rating " + std::to_string(r) + " is outside the TM124 scale 1..5");
      }
    }
    y[i] = s.MeanRating();
    for (int j = 0; j < p; ++j) {
      x[i][j] = SmoothnessFeatureValue(s.features, features[j]);
      if (!std::isfinite(x[i][j])) {
        ThrowBadInput("specimen '" + s.id + "' has no value for feature '" + features[j] + "'");
      }
    }
  }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  const LinearFit fit = SolveLeastSquares(x, y, all);

  SmoothnessModel model;
  model.name = name;
  model.features = features;
  model.intercept = fit.intercept;
  model.coefficients = fit.coefficients;
  model.training_set = specimens;
  model.training_source = training_source;
  model.created = UtcNowIso8601();

  SmoothnessFitStatistics& st = model.fit;
  st.specimen_count = n;
  std::vector<double> predicted(n);
  double ss = 0;
  for (int i = 0; i < n; ++i) {
    predicted[i] = Predict(fit, x[i]);
    ss += (y[i] - predicted[i]) * (y[i] - predicted[i]);
  }
  st.r2 = RSquared(y, predicted);
  st.rmse = std::sqrt(ss / n);
  double loo_ss = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<int> rest;
    for (int k = 0; k < n; ++k) if (k != i) rest.push_back(k);
    const LinearFit partial = SolveLeastSquares(x, y, rest);
    // Graded as the model would grade it: clamped to the scale.
    const double residual = y[i] - std::clamp(Predict(partial, x[i]), 1.0, 5.0);
    st.loo_residuals.push_back(residual);
    loo_ss += residual * residual;
    st.loo_max_abs_error = std::max(st.loo_max_abs_error, std::abs(residual));
  }
  st.loo_rmse = std::sqrt(loo_ss / n);
  for (const std::string& feature : SmoothnessFeatureNames()) {
    std::vector<std::vector<double>> single(n, std::vector<double>(1));
    bool complete = true;
    for (int i = 0; i < n; ++i) {
      single[i][0] = SmoothnessFeatureValue(specimens[i].features, feature);
      complete = complete && std::isfinite(single[i][0]);
    }
    if (!complete) continue;
    const LinearFit f1 = SolveLeastSquares(single, y, all);
    std::vector<double> p1(n);
    for (int i = 0; i < n; ++i) p1[i] = Predict(f1, single[i]);
    st.r2_per_feature.emplace_back(feature, RSquared(y, p1));
  }
  return model;
}

std::vector<SmoothnessSpecimen> ThesisTable51Specimens() {
  struct Row { const char* id; double a, s, d, rating; };
  static constexpr Row kRows[] = {
      {"thesis-5.1-#01", 1.12, 0.498, 0.28, 1},   {"thesis-5.1-#02", 1.01, 0.499, 0.36, 1},
      {"thesis-5.1-#03", 0.89, 0.501, 0.27, 2},   {"thesis-5.1-#04", 0.88, 0.506, 0.23, 2},
      {"thesis-5.1-#05", 0.64, 0.509, 0.16, 3.5}, {"thesis-5.1-#06", 0.71, 0.509, 0.17, 3.5},
      {"thesis-5.1-#07", 0.76, 0.507, 0.18, 3},   {"thesis-5.1-#08", 0.68, 0.521, 0.14, 3},
      {"thesis-5.1-#09", 0.31, 0.523, 0.06, 4},   {"thesis-5.1-#10", 0.34, 0.523, 0.0007, 4.5},
  };
  std::vector<SmoothnessSpecimen> out;
  for (const Row& r : kRows) {
    SmoothnessSpecimen s;
    s.id = r.id;
    s.features.amplitude_mm = r.a;
    s.features.sharpness = r.s;
    s.features.density_mm_per_cm2 = r.d;
    s.ratings = {r.rating};
    out.push_back(s);
  }
  return out;
}

std::vector<SmoothnessSpecimen> ReadSmoothnessSpecimensCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) ThrowBadInput("cannot open the specimen table '" + path + "'");
  std::string line;
  std::vector<std::string> header;
  std::vector<SmoothnessSpecimen> out;
  int line_no = 0;
  int col_id = -1, col_a = -1, col_s = -1, col_d = -1;
  std::vector<int> col_ratings;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const auto cells = SplitCsv(line);
    if (header.empty()) {
      header = cells;
      for (int i = 0; i < static_cast<int>(header.size()); ++i) {
        const std::string& h = header[i];
        if (h == "id") col_id = i;
        else if (h == "amplitude_mm") col_a = i;
        else if (h == "sharpness") col_s = i;
        else if (h == "density_mm_per_cm2") col_d = i;
        else if (h.rfind("rating", 0) == 0) col_ratings.push_back(i);
      }
      if (col_id < 0 || col_a < 0 || col_s < 0 || col_d < 0 || col_ratings.empty()) {
        ThrowBadInput("'" + path + "': the header must name id, amplitude_mm, sharpness, density_mm_per_cm2 "
                      "and at least one rating column (rating_1, rating_2, rating_3)");
      }
      continue;
    }
    if (cells.size() != header.size()) {
      ThrowBadInput("'" + path + "' line " + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                    " cells, the header has " + std::to_string(header.size()));
    }
    auto number = [&](int col, bool allow_empty) {
      const std::string& c = cells[col];
      if (c.empty()) {
        if (allow_empty) return kNaN;
        ThrowBadInput("'" + path + "' line " + std::to_string(line_no) + ": column '" + header[col] + "' is empty");
      }
      try {
        std::size_t used = 0;
        const double v = std::stod(c, &used);
        if (used != c.size()) throw std::invalid_argument(c);
        return v;
      } catch (const std::exception&) {
        ThrowBadInput("'" + path + "' line " + std::to_string(line_no) + ": '" + c + "' in column '" +
                      header[col] + "' is not a number");
      }
    };
    SmoothnessSpecimen s;
    s.id = cells[col_id];
    s.features.amplitude_mm = number(col_a, true);
    s.features.sharpness = number(col_s, true);
    s.features.density_mm_per_cm2 = number(col_d, true);
    for (int c : col_ratings) {
      if (cells[c].empty()) continue;
      s.ratings.push_back(number(c, false));
    }
    if (s.ratings.empty()) {
      ThrowBadInput("'" + path + "' line " + std::to_string(line_no) + ": specimen '" + s.id + "' has no rating");
    }
    out.push_back(std::move(s));
  }
  if (out.empty()) ThrowBadInput("'" + path + "' holds no specimen rows");
  return out;
}

Json SmoothnessModelToJson(const SmoothnessModel& m) {
  Json j = Json::MakeObject();
  j["format"] = kSmoothnessModelFormat;
  j["format_version"] = m.format_version;
  j["name"] = m.name;
  j["standard"] = m.standard;
  j["model"] = "linear: score = intercept + sum(coefficient_i * feature_i), clamped to 1..5; "
               "no wrinkle found = 5; grade = nearest replica of 1, 2, 3, 3.5, 4, 5";
  j["features"] = m.features;
  j["intercept"] = m.intercept;
  j["coefficients"] = m.coefficients;
  Json& fit = j["fit"];
  fit = Json::MakeObject();
  fit["specimen_count"] = m.fit.specimen_count;
  fit["r2"] = m.fit.r2;
  fit["rmse_grades"] = m.fit.rmse;
  fit["loo_rmse_grades"] = m.fit.loo_rmse;
  fit["loo_max_abs_error_grades"] = m.fit.loo_max_abs_error;
  Json per = Json::MakeObject();
  for (const auto& [name, r2] : m.fit.r2_per_feature) per[name] = r2;
  fit["r2_per_feature"] = per;
  fit["loo_residuals_grades"] = m.fit.loo_residuals;
  Json& training = j["training_set"];
  training = Json::MakeObject();
  training["source"] = m.training_source;
  Json rows = Json::MakeArray();
  for (const auto& s : m.training_set) rows.PushBack(SpecimenJson(s));
  training["specimens"] = rows;
  j["created"] = m.created;
  j["reproduce"] = m.reproduce;
  j["notes"] = m.notes;
  return j;
}

SmoothnessModel SmoothnessModelFromJson(const Json& j, const std::string& source) {
  auto bad = [&](const std::string& why) -> void {
    ThrowBadInput("'" + source + "' is not a usable smoothness model: " + why);
  };
  if (!j.is_object()) bad("not a JSON object");
  if (j.GetString("format", "") != kSmoothnessModelFormat) {
    bad("its format is '" + j.GetString("format", "(none)") + "', expected '" + kSmoothnessModelFormat + "'");
  }
  SmoothnessModel m;
  try {
    m.format_version = j.At("format_version").AsInt();
    if (m.format_version != kSmoothnessModelFormatVersion) {
      bad("format_version " + std::to_string(m.format_version) + " is not supported (this program reads " +
          std::to_string(kSmoothnessModelFormatVersion) + "); refit it with 'fabricqa-cli wrinkle-model --fit'");
    }
    m.name = j.GetString("name", "");
    m.standard = j.GetString("standard", kSmoothnessStandard);
    for (const Json& f : j.At("features").AsArray()) m.features.push_back(f.AsString());
    m.intercept = j.At("intercept").AsDouble();
    for (const Json& c : j.At("coefficients").AsArray()) m.coefficients.push_back(c.AsDouble());
    if (const Json* fit = j.Find("fit")) {
      m.fit.specimen_count = static_cast<int>(fit->GetDouble("specimen_count", 0));
      m.fit.r2 = fit->GetDouble("r2", kNaN);
      m.fit.rmse = fit->GetDouble("rmse_grades", kNaN);
      m.fit.loo_rmse = fit->GetDouble("loo_rmse_grades", kNaN);
      m.fit.loo_max_abs_error = fit->GetDouble("loo_max_abs_error_grades", kNaN);
      if (const Json* per = fit->Find("r2_per_feature")) {
        for (const auto& [k, v] : per->AsObject()) m.fit.r2_per_feature.emplace_back(k, v.AsDouble());
      }
      if (const Json* res = fit->Find("loo_residuals_grades")) {
        for (const Json& r : res->AsArray()) m.fit.loo_residuals.push_back(r.AsDouble());
      }
    }
    if (const Json* training = j.Find("training_set")) {
      m.training_source = training->GetString("source", "");
      if (const Json* rows = training->Find("specimens")) {
        for (const Json& row : rows->AsArray()) {
          SmoothnessSpecimen s;
          s.id = row.GetString("id", "");
          s.features.amplitude_mm = NumberOrNaN(row, "amplitude_mm");
          s.features.sharpness = NumberOrNaN(row, "sharpness");
          s.features.density_mm_per_cm2 = NumberOrNaN(row, "density_mm_per_cm2");
          if (const Json* r = row.Find("ratings")) for (const Json& v : r->AsArray()) s.ratings.push_back(v.AsDouble());
          m.training_set.push_back(s);
        }
      }
    }
    m.created = j.GetString("created", "");
    m.reproduce = j.GetString("reproduce", "");
    m.notes = j.GetString("notes", "");
  } catch (const Error& e) {
    if (std::string(e.what()).find(source) != std::string::npos) throw;
    bad(e.what());
  }
  if (m.features.empty()) bad("it lists no feature");
  if (m.features.size() != m.coefficients.size()) bad("features and coefficients differ in number");
  for (const auto& f : m.features) {
    const auto& known = SmoothnessFeatureNames();
    if (std::find(known.begin(), known.end(), f) == known.end()) bad("unknown feature '" + f + "'");
  }
  if (!std::isfinite(m.intercept)) bad("the intercept is not a number");
  for (double c : m.coefficients) if (!std::isfinite(c)) bad("a coefficient is not a number");
  return m;
}

SmoothnessModel ReadSmoothnessModel(const std::string& path) {
  return SmoothnessModelFromJson(Json::ReadFile(path), path);
}

void WriteSmoothnessModel(const std::string& path, const SmoothnessModel& model) {
  WriteFileAtomically(path, SmoothnessModelToJson(model).Dump(2) + "\n");
}

std::string DefaultSmoothnessModelPath() {
  return (std::filesystem::path(ResourcesDir()) / "models" / "smoothness_tm124_v1.json").string();
}

namespace {
std::filesystem::path UserModelPath() {
  return std::filesystem::path(UserConfigDir()) / "models" / "smoothness_tm124.json";
}
}  // namespace

std::string ActiveSmoothnessModelPath() {
  const auto user = UserModelPath();
  std::error_code ec;
  if (std::filesystem::exists(user, ec)) return user.string();
  return DefaultSmoothnessModelPath();
}

std::string ActivateSmoothnessModel(const SmoothnessModel& model) {
  const auto path = UserModelPath();
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) ThrowBadInput("cannot create '" + path.parent_path().string() + "': " + ec.message());
  std::string kept;
  if (std::filesystem::exists(path, ec)) {
    std::string stamp = UtcNowIso8601();
    std::replace(stamp.begin(), stamp.end(), ':', '-');
    const auto old = path.parent_path() / ("smoothness_tm124.replaced-" + stamp + ".json");
    std::filesystem::copy_file(path, old, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) ThrowBadInput("cannot keep the previous model as '" + old.string() + "': " + ec.message());
    kept = old.string();
  }
  WriteSmoothnessModel(path.string(), model);
  return kept;
}

TriplicateSmoothness GradeTriplicate(const SmoothnessModel& model, const std::vector<SmoothnessFeatures>& specimens) {
  if (specimens.size() != 3) {
    ThrowUsage("AATCC TM124 grades specimens in threes; got " + std::to_string(specimens.size()));
  }
  TriplicateSmoothness t;
  for (const auto& f : specimens) {
    t.specimens.push_back(GradeSmoothness(model, f));
    t.mean_grade += t.specimens.back().grade / 3.0;
    t.mean_score += t.specimens.back().score / 3.0;
  }
  t.reported_grade = std::round(t.mean_grade * 10.0) / 10.0;
  return t;
}

}  // namespace fabricqa
