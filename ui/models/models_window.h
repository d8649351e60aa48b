#pragma once
// Tools > Grade Models: the installed grade models per scale (version, provenance, fit
// statistics), the training set the engineer builds from measured specimens in the results store
// or a feature CSV with the observers' ratings, the refit in the job queue with its
// cross-validated error shown before anything changes, and activation of the new model (a new
// versioned file; the earlier ones stay and can be activated again).
#include <QWidget>

#include <memory>
#include <set>
#include <vector>

#include "core/grade/model_registry.h"
#include "core/jobs/job_queue.h"
#include "core/store/records.h"
#include "ui/models/model_jobs.h"
#include "ui/models/training_set.h"

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace fabricqa::ui {

class ModelsWindow : public QWidget {
  Q_OBJECT

 public:
  // `queue` must outlive the window; `db_path`: the results store (empty: none).
  ModelsWindow(JobQueue& queue, const QString& db_path, QWidget* parent = nullptr);
  ~ModelsWindow() override;

  // Where models are installed (tests use temporary folders).
  void setRegistry(ModelRegistry registry);
  const ModelRegistry& registry() const { return registry_; }
  void setDatabase(const QString& db_path);

  QString scale() const;
  void selectScale(const QString& key);
  void refreshInstalled();

  // Training set editing.
  const TrainingSet& trainingSet() const { return set_; }
  // Measured specimens in the store, newest first; false (and the reason shown) when it cannot be read.
  bool loadStoredMeasurements(std::vector<ResultRow>& rows);
  void addMeasurements(const std::vector<std::int64_t>& measurement_ids);
  bool importCsv(const QString& path);
  void removeRows(const std::vector<int>& rows);
  // Types into the table cell as the engineer would; false when the text is no rating.
  bool setRating(int row, int observer, const QString& text);
  void setCrossValidation(int folds, int repeats);
  void setWholeGradesOnly(bool whole);

  // Job ids, 0 when nothing was started (the reason is in statusText()).
  JobId refit();
  JobId activateCandidate();
  JobId activateInstalled(int row);

  std::shared_ptr<const ModelCandidate> candidate() const { return candidate_; }
  RefitSettings refitSettings() const;
  QString candidateText() const;
  QString detailsText() const;
  QString statusText() const;
  QTableWidget* installedTable() const { return installed_table_; }
  QTableWidget* trainingTable() const { return training_table_; }
  QPushButton* activateButton() const { return activate_button_; }
  QPushButton* refitButton() const { return refit_button_; }

 signals:
  void refitFinished(bool ok);
  void activationFinished(bool ok);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void onScaleChanged();
  void onJobChanged(const JobSnapshot& snapshot);
  void showInstalledDetails();
  void rebuildTrainingTable();
  void onTrainingCellChanged(int row, int column);
  void pickFromHistory();
  void chooseCsv();
  void loadActiveTrainingSet();
  void setStatus(const QString& text, bool error);
  void clearCandidate();
  JobId submitActivation(JobSpec spec);

  JobQueue& queue_;
  JobQueue::ListenerId listener_ = 0;
  QString db_path_;
  ModelRegistry registry_;
  std::vector<InstalledModel> installed_;
  TrainingSet set_;
  std::vector<std::string> model_features_;  // TM124: the active model's features
  ProjectionMethod projection_ = ProjectionMethod::kLda;
  std::shared_ptr<const ModelCandidate> candidate_;
  JobId refit_job_ = 0;
  JobId activate_job_ = 0;
  bool filling_table_ = false;

  QLabel* scale_label_;
  QComboBox* scale_combo_;
  QGroupBox* installed_group_;
  QTableWidget* installed_table_;
  QPlainTextEdit* details_;
  QPushButton* reactivate_button_;
  QGroupBox* training_group_;
  QTableWidget* training_table_;
  QPushButton* history_button_;
  QPushButton* csv_button_;
  QPushButton* current_set_button_;
  QPushButton* remove_button_;
  QLabel* folds_label_;
  QSpinBox* folds_spin_;
  QLabel* repeats_label_;
  QSpinBox* repeats_spin_;
  QCheckBox* whole_grades_check_;
  QPushButton* refit_button_;
  QProgressBar* progress_;
  QGroupBox* candidate_group_;
  QPlainTextEdit* candidate_text_;
  QPushButton* activate_button_;
  QLabel* status_;
};

}  // namespace fabricqa::ui
