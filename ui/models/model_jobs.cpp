#include "ui/models/model_jobs.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/store/results_store.h"

namespace fabricqa::ui {
namespace fs = std::filesystem;

namespace {

Json RowsJson(const std::string& scale, const std::vector<TrainingRow>& rows) {
  Json list = Json::MakeArray();
  for (const TrainingRow& row : rows) {
    Json r = Json::MakeObject();
    r["specimen"] = row.specimen;
    r["source"] = row.source;
    if (row.measurement_id > 0) r["measurement_id"] = static_cast<double>(row.measurement_id);
    std::vector<double> ratings;
    for (double v : row.ratings) {
      if (std::isfinite(v)) ratings.push_back(v);
    }
    r["ratings"] = ratings;
    r["label"] = FormatRating(scale, RowLabel(scale, row));
    list.PushBack(std::move(r));
  }
  return list;
}

std::string SourcesSummary(const std::vector<TrainingRow>& rows) {
  int stored = 0;
  std::set<std::string> files;
  for (const TrainingRow& row : rows) {
    if (row.measurement_id > 0) {
      ++stored;
    } else {
      files.insert(row.source);
    }
  }
  std::string text = std::to_string(rows.size()) + " specimens rated in the Grade models window";
  if (stored > 0) text += "; " + std::to_string(stored) + " measured specimens from the results store";
  for (const auto& f : files) text += "; rows from " + f;
  return text;
}

void RecordInStore(const std::string& db_path, const std::string& scale, const InstalledModel& m,
                   const std::string& id) {
  if (db_path.empty()) return;
  auto store = ResultsStore::Open(db_path);
  ModelRecord record;
  record.id = id;
  record.kind = GetModelScaleInfo(scale).kind;
  record.version = std::to_string(m.version);
  record.file_path = m.path;
  record.active = true;
  store->AddModel(record);
}

}  // namespace

void ValidateModelFile(const std::string& scale, const std::string& path) {
  if (IsSmoothnessScale(scale)) {
    ReadSmoothnessModel(path);
    return;
  }
  const GradeModel model = GradeModel::Load(path);
  if (model.scale() != PillingScaleOf(scale)) {
    ThrowBadInput("'" + path + "' is a " + GetScale(model.scale()).standard + " model, not one for the " +
                  GetModelScaleInfo(scale).title + " scale");
  }
}

Json ModelFileFitJson(const std::string& scale, const std::string& path) {
  if (IsSmoothnessScale(scale)) return SmoothnessFitJson(ReadSmoothnessModel(path));
  const GradeModel model = GradeModel::Load(path);
  return model.cross_validation().is_object() ? model.cross_validation() : Json::MakeObject();
}

Json ModelFileProvenance(const std::string& scale, const std::string& path) {
  Json p = Json::MakeObject();
  if (IsSmoothnessScale(scale)) {
    const SmoothnessModel m = ReadSmoothnessModel(path);
    p["name"] = m.name;
    p["created"] = m.created;
    p["source"] = m.training_source;
    p["rows"] = static_cast<int>(m.training_set.size());
    p["notes"] = m.notes;
    p["reproduce"] = m.reproduce;
    return p;
  }
  const GradeModel m = GradeModel::Load(path);
  const Json& t = m.provenance();
  p["name"] = fs::path(path).stem().string();
  p["created"] = t.GetString("created_utc", "");
  p["source"] = t.GetString("source", "");
  if (const Json* n = t.Find("specimens"); n && n->is_number()) p["rows"] = n->AsInt();
  p["notes"] = t.Contains("user") ? "activated by " + t.GetString("user", "") : std::string();
  p["reproduce"] = t.GetString("command", "");
  return p;
}

JobSpec MakeRefitJob(TrainingSet set, RefitSettings settings) {
  JobSpec spec;
  spec.name = "Refit " + GetModelScaleInfo(settings.scale).title + " model";
  spec.priority = JobPriority::kInteractive;
  auto shared_set = std::make_shared<TrainingSet>(std::move(set));
  if (IsSmoothnessScale(settings.scale)) {
    spec.stages.push_back({"least squares and leave-one-out", 1.0, [shared_set, settings](JobContext& ctx) {
      auto c = std::make_shared<ModelCandidate>();
      c->scale = settings.scale;
      c->rows = shared_set->rows;
      const auto specimens = SmoothnessTrainingRows(*shared_set, settings.features);
      ctx.Progress(0.2, "fitting");
      c->smoothness = FitSmoothnessModel(specimens, settings.features, "candidate", SourcesSummary(c->rows));
      c->fit = SmoothnessFitJson(c->smoothness);
      ctx.result() = std::shared_ptr<const ModelCandidate>(c);
    }});
    return spec;
  }
  auto candidate = std::make_shared<ModelCandidate>();
  auto table = std::make_shared<FeatureTable>();
  spec.stages.push_back({"check the training set", 0.05, [shared_set, settings, candidate, table](JobContext&) {
    candidate->scale = settings.scale;
    candidate->rows = shared_set->rows;
    *table = PillingTrainingTable(*shared_set, settings.cv.folds);
    table->source = SourcesSummary(candidate->rows);
  }});
  spec.stages.push_back({"cross-validation", 0.85, [settings, candidate, table](JobContext& ctx) {
    candidate->cross_validation = EvaluateRepeatedCrossValidation(
        *table, settings.train, settings.cv, [&ctx](double f, const std::string& s) { ctx.Progress(f, s); },
        ctx.token().get());
    candidate->fit = candidate->cross_validation.ToJson();
  }});
  spec.stages.push_back({"train the model on all specimens", 0.10, [settings, candidate, table](JobContext& ctx) {
    candidate->pilling = std::make_shared<GradeModel>(GradeModel::Train(*table, settings.train));
    candidate->pilling->cross_validation() = candidate->fit;
    ctx.result() = std::shared_ptr<const ModelCandidate>(candidate);
  }});
  return spec;
}

JobSpec MakeActivateJob(std::shared_ptr<const ModelCandidate> candidate, ModelRegistry registry,
                        std::string db_path, std::string user) {
  JobSpec spec;
  spec.name = "Activate " + GetModelScaleInfo(candidate->scale).title + " model";
  spec.priority = JobPriority::kInteractive;
  spec.stages.push_back({"write and activate", 1.0, [candidate, registry, db_path, user](JobContext& ctx) mutable {
    const std::string& scale = candidate->scale;
    const ModelScaleInfo& info = GetModelScaleInfo(scale);
    ActivationResult result;
    try {
      result.previous_path = registry.ActivePath(scale);
    } catch (const Error&) {
    }
    const int version = registry.NextVersion(scale);
    const std::string name = fs::path(ModelFileName(info, version)).stem().string();
    const std::string now = UtcNowIso8601();
    std::string bytes;
    if (IsSmoothnessScale(scale)) {
      SmoothnessModel m = candidate->smoothness;
      m.name = name;
      m.created = now;
      m.reproduce = "refitted in the FabricQA Grade models window from the training_set below";
      m.notes = "version " + std::to_string(version) + ", activated by " + user + " on " + now +
                (result.previous_path.empty() ? std::string() : "; replaced " + result.previous_path);
      // Who activated it and from which measurements: the format's training_set keeps only ids,
      // features and ratings.
      Json j = SmoothnessModelToJson(m);
      Json& p = j["provenance"];
      p["version"] = version;
      p["user"] = user;
      p["activated_utc"] = now;
      p["training_rows"] = RowsJson(scale, candidate->rows);
      if (!result.previous_path.empty()) p["replaced"] = result.previous_path;
      bytes = j.Dump(2) + "\n";
    } else {
      // The file's "training" object is the model's provenance.
      Json m = candidate->pilling->ToJson();
      Json& p = m["training"];
      p["version"] = version;
      p["user"] = user;
      p["activated_utc"] = now;
      p["command"] = "trained in the FabricQA Grade models window from training_rows";
      p["training_rows"] = RowsJson(scale, candidate->rows);
      if (!result.previous_path.empty()) p["replaced"] = result.previous_path;
      bytes = m.Dump(2) + "\n";
    }
    result.model = registry.Install(scale, version, bytes, [&](const std::string& p) { ValidateModelFile(scale, p); });
    result.model_id = name;
    RecordInStore(db_path, scale, result.model, name);
    FQA_LOG_INFO << "active " << info.title << " model: " << result.model.path << " (previous: " << result.previous_path
                 << ")";
    ctx.result() = result;
  }});
  return spec;
}

JobSpec MakeReactivateJob(std::string scale, std::string path, ModelRegistry registry, std::string db_path) {
  JobSpec spec;
  spec.name = "Activate " + GetModelScaleInfo(scale).title + " model";
  spec.priority = JobPriority::kInteractive;
  spec.stages.push_back({"check and activate", 1.0, [scale, path, registry, db_path](JobContext& ctx) mutable {
    ActivationResult result;
    try {
      result.previous_path = registry.ActivePath(scale);
    } catch (const Error&) {
    }
    const InstalledModel m = registry.Adopt(scale, path, [&](const std::string& p) { ValidateModelFile(scale, p); });
    result.model = m;
    result.model_id = fs::path(m.path).stem().string();
    RecordInStore(db_path, scale, m, result.model_id);
    ctx.result() = result;
  }});
  return spec;
}

}  // namespace fabricqa::ui
