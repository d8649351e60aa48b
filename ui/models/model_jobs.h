#pragma once
// The Grade models window's work as job-queue jobs (never on the GUI thread): refitting a
// candidate model from a training set, with its cross-validated error, and activating a
// candidate (a new versioned file through the registry, recorded in the results store) or an
// installed model. Plain C++: the window only submits these and shows their results.
#include <memory>
#include <string>
#include <vector>

#include "core/common/json.h"
#include "core/grade/cross_validation.h"
#include "core/grade/grade_model.h"
#include "core/grade/model_registry.h"
#include "core/jobs/job.h"
#include "core/wrinkle/smoothness_model.h"
#include "ui/models/training_set.h"

namespace fabricqa::ui {

struct RefitSettings {
  std::string scale;                  // "tm124", "astm", "fuzz"
  std::vector<std::string> features;  // TM124: the model's features; pilling: the set's columns
  GradeTrainOptions train;            // pilling / fuzzing
  CrossValidationOptions cv;          // pilling / fuzzing: 3 folds x 10 repeats by default
};

// A refitted model that is not active yet, with the statistics the engineer decides on.
struct ModelCandidate {
  std::string scale;
  SmoothnessModel smoothness;            // TM124
  std::shared_ptr<GradeModel> pilling;   // pilling / fuzzing
  CrossValidationReport cross_validation;
  Json fit;  // SmoothnessFitJson, or the cross-validation report's ToJson: what the window shows
  std::vector<TrainingRow> rows;
};

// Result (JobSnapshot::result): std::shared_ptr<const ModelCandidate>. Bad training sets fail the
// job with Error(kBadInput) saying what to fix.
JobSpec MakeRefitJob(TrainingSet set, RefitSettings settings);

struct ActivationResult {
  InstalledModel model;
  std::string previous_path;
  std::string model_id;  // the results store's models.id (file stem)
};

// Writes the candidate as the next version into the registry's user folder (validated by loading
// it back), makes it active, and records it in the store at db_path (skipped when empty).
// Result: ActivationResult.
JobSpec MakeActivateJob(std::shared_ptr<const ModelCandidate> candidate, ModelRegistry registry,
                        std::string db_path, std::string user);
// Re-activates an installed model file after loading it. Result: ActivationResult.
JobSpec MakeReactivateJob(std::string scale, std::string path, ModelRegistry registry, std::string db_path);

// Loads the file as a model of the scale; throws Error(kBadInput) naming the file if it is not.
void ValidateModelFile(const std::string& scale, const std::string& path);
// The statistics shown for an installed model file (as ModelCandidate::fit). Throws for a file
// that is no model.
Json ModelFileFitJson(const std::string& scale, const std::string& path);
// Version, creation date, training rows, provenance text of a model file.
Json ModelFileProvenance(const std::string& scale, const std::string& path);

}  // namespace fabricqa::ui
