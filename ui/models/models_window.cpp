#include "ui/models/models_window.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/store/results_store.h"
#include "ui/models/model_summary.h"
#include "ui/models/models_window_columns.h"

namespace fabricqa::ui {

using namespace models_window;

namespace {

QString UserName() {
  for (const char* v : {"USER", "LOGNAME", "USERNAME"}) {
    const QString name = qEnvironmentVariable(v);
    if (!name.isEmpty()) return name;
  }
  return QStringLiteral("unknown");
}

// Without a resources folder (a broken installation) the window still lists the lab's models.
ModelRegistry DefaultRegistry() {
  try {
    return ModelRegistry();
  } catch (const Error& e) {
    FQA_LOG_ERROR << "grade models: " << e.what();
    return ModelRegistry(DefaultUserModelsDir(), std::string());
  }
}

}  // namespace

ModelsWindow::ModelsWindow(JobQueue& queue, const QString& db_path, QWidget* parent)
    : QWidget(parent), queue_(queue), db_path_(db_path), registry_(DefaultRegistry()) {
  setObjectName(QStringLiteral("gradeModelsWindow"));
  auto* layout = new QVBoxLayout(this);

  auto* scale_row = new QHBoxLayout;
  scale_label_ = new QLabel(this);
  scale_combo_ = new QComboBox(this);
  scale_combo_->setObjectName(QStringLiteral("scaleCombo"));
  for (const ModelScaleInfo& s : KnownModelScales()) scale_combo_->addItem(Q(s.title), Q(s.key));
  scale_row->addWidget(scale_label_);
  scale_row->addWidget(scale_combo_, 1);
  layout->addLayout(scale_row);

  auto* splitter = new QSplitter(Qt::Vertical, this);
  layout->addWidget(splitter, 1);

  installed_group_ = new QGroupBox(splitter);
  auto* installed_layout = new QHBoxLayout(installed_group_);
  auto* installed_left = new QVBoxLayout;
  installed_table_ = new QTableWidget(0, 6, installed_group_);
  installed_table_->setObjectName(QStringLiteral("installedModels"));
  installed_table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  installed_table_->setSelectionMode(QAbstractItemView::SingleSelection);
  installed_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  installed_table_->horizontalHeader()->setStretchLastSection(true);
  installed_table_->verticalHeader()->hide();
  reactivate_button_ = new QPushButton(installed_group_);
  installed_left->addWidget(installed_table_, 1);
  installed_left->addWidget(reactivate_button_, 0, Qt::AlignLeft);
  details_ = new QPlainTextEdit(installed_group_);
  details_->setReadOnly(true);
  details_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  installed_layout->addLayout(installed_left, 3);
  installed_layout->addWidget(details_, 2);

  training_group_ = new QGroupBox(splitter);
  auto* training_layout = new QVBoxLayout(training_group_);
  training_table_ = new QTableWidget(0, kFirstFeatureColumn, training_group_);
  training_table_->setObjectName(QStringLiteral("trainingSet"));
  training_table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  training_table_->verticalHeader()->hide();
  training_layout->addWidget(training_table_, 1);
  auto* training_buttons = new QHBoxLayout;
  history_button_ = new QPushButton(training_group_);
  csv_button_ = new QPushButton(training_group_);
  current_set_button_ = new QPushButton(training_group_);
  remove_button_ = new QPushButton(training_group_);
  for (QPushButton* b : {history_button_, csv_button_, current_set_button_, remove_button_}) training_buttons->addWidget(b);
  training_buttons->addStretch(1);
  training_layout->addLayout(training_buttons);
  auto* refit_row = new QHBoxLayout;
  folds_label_ = new QLabel(training_group_);
  folds_spin_ = new QSpinBox(training_group_);
  folds_spin_->setRange(2, 10);
  folds_spin_->setValue(3);
  repeats_label_ = new QLabel(training_group_);
  repeats_spin_ = new QSpinBox(training_group_);
  repeats_spin_->setRange(1, 100);
  repeats_spin_->setValue(10);
  whole_grades_check_ = new QCheckBox(training_group_);
  refit_button_ = new QPushButton(training_group_);
  refit_button_->setObjectName(QStringLiteral("refitButton"));
  progress_ = new QProgressBar(training_group_);
  progress_->setRange(0, 100);
  progress_->setValue(0);
  for (QWidget* w : std::initializer_list<QWidget*>{folds_label_, folds_spin_, repeats_label_, repeats_spin_,
                                                    whole_grades_check_, refit_button_}) {
    refit_row->addWidget(w);
  }
  refit_row->addWidget(progress_, 1);
  training_layout->addLayout(refit_row);

  candidate_group_ = new QGroupBox(splitter);
  auto* candidate_layout = new QVBoxLayout(candidate_group_);
  candidate_text_ = new QPlainTextEdit(candidate_group_);
  candidate_text_->setObjectName(QStringLiteral("candidateText"));
  candidate_text_->setReadOnly(true);
  candidate_text_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  activate_button_ = new QPushButton(candidate_group_);
  activate_button_->setObjectName(QStringLiteral("activateButton"));
  activate_button_->setEnabled(false);
  candidate_layout->addWidget(candidate_text_, 1);
  candidate_layout->addWidget(activate_button_, 0, Qt::AlignLeft);

  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("modelsStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(status_);

  connect(scale_combo_, &QComboBox::currentIndexChanged, this, [this] { onScaleChanged(); });
  connect(installed_table_, &QTableWidget::itemSelectionChanged, this, [this] { showInstalledDetails(); });
  connect(reactivate_button_, &QPushButton::clicked, this, [this] {
    const auto rows = installed_table_->selectionModel()->selectedRows();
    if (!rows.isEmpty()) activateInstalled(rows.front().row());
  });
  connect(training_table_, &QTableWidget::cellChanged, this, &ModelsWindow::onTrainingCellChanged);
  connect(history_button_, &QPushButton::clicked, this, &ModelsWindow::pickFromHistory);
  connect(csv_button_, &QPushButton::clicked, this, &ModelsWindow::chooseCsv);
  connect(current_set_button_, &QPushButton::clicked, this, &ModelsWindow::loadActiveTrainingSet);
  connect(remove_button_, &QPushButton::clicked, this, [this] {
    std::vector<int> rows;
    for (const QModelIndex& i : training_table_->selectionModel()->selectedRows()) rows.push_back(i.row());
    removeRows(rows);
  });
  connect(refit_button_, &QPushButton::clicked, this, [this] { refit(); });
  connect(activate_button_, &QPushButton::clicked, this, [this] { activateCandidate(); });

  // Job events arrive on worker threads; only this window's jobs matter, on the GUI thread.
  QPointer<ModelsWindow> self(this);
  listener_ = queue_.AddListener([self](const JobSnapshot& snapshot) {
    if (!IsFinished(snapshot.state) && snapshot.state != JobState::kRunning) return;
    QMetaObject::invokeMethod(
        self.data(), [self, snapshot] { if (self) self->onJobChanged(snapshot); }, Qt::QueuedConnection);
  });

  retranslateUi();
  onScaleChanged();
  resize(1000, 760);
}

ModelsWindow::~ModelsWindow() { queue_.RemoveListener(listener_); }

void ModelsWindow::setRegistry(ModelRegistry registry) {
  registry_ = std::move(registry);
  onScaleChanged();
}

void ModelsWindow::setDatabase(const QString& db_path) { db_path_ = db_path; }

QString ModelsWindow::scale() const { return scale_combo_->currentData().toString(); }

void ModelsWindow::selectScale(const QString& key) {
  const int index = scale_combo_->findData(key);
  if (index >= 0) scale_combo_->setCurrentIndex(index);
}

void ModelsWindow::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

QString ModelsWindow::statusText() const { return status_->text(); }
QString ModelsWindow::candidateText() const { return candidate_text_->toPlainText(); }
QString ModelsWindow::detailsText() const { return details_->toPlainText(); }

void ModelsWindow::clearCandidate() {
  candidate_.reset();
  candidate_text_->setPlainText(tr("Refit to see the new model's cross-validated error here before it is activated."));
  activate_button_->setEnabled(false);
}

void ModelsWindow::onScaleChanged() {
  const std::string key = scale().toStdString();
  set_ = TrainingSet{};
  set_.scale = key;
  model_features_.clear();
  projection_ = ProjectionMethod::kLda;
  bool whole = false;
  // The features and projection of the active model: a refit replaces it like for like.
  try {
    const std::string active = registry_.ActivePath(key);
    if (IsSmoothnessScale(key)) {
      model_features_ = ReadSmoothnessModel(active).features;
    } else {
      const GradeModel model = GradeModel::Load(active);
      set_.feature_names = model.feature_names();
      projection_ = model.projection().method;
      whole = model.classes().size() == GetScale(model.scale()).whole_grades.size() &&
              model.classes().size() != GetScale(model.scale()).grades.size();
    }
  } catch (const Error& e) {
    setStatus(tr("No usable active model for this scale: %1").arg(Q(e.what())), true);
  }
  if (IsSmoothnessScale(key)) {
    set_.feature_names = SmoothnessFeatureNames();
    if (model_features_.empty()) model_features_ = {"amplitude_mm"};
  } else if (set_.feature_names.empty()) {
    set_.feature_names = DefaultPillingModelFeatures();
  }
  const bool pilling = !IsSmoothnessScale(key);
  whole_grades_check_->setChecked(whole);
  for (QWidget* w : std::initializer_list<QWidget*>{folds_label_, folds_spin_, repeats_label_, repeats_spin_}) {
    w->setVisible(pilling);
  }
  whole_grades_check_->setVisible(pilling && key == "astm");
  clearCandidate();
  rebuildTrainingTable();
  refreshInstalled();
}

void ModelsWindow::refreshInstalled() {
  const QString key = scale();
  installed_table_->setRowCount(0);
  details_->clear();
  try {
    installed_ = registry_.Installed(key.toStdString());
  } catch (const Error& e) {
    installed_.clear();
    setStatus(Q(e.what()), true);
    return;
  }
  installed_table_->setRowCount(static_cast<int>(installed_.size()));
  int active_row = -1;
  for (int r = 0; r < static_cast<int>(installed_.size()); ++r) {
    const InstalledModel& m = installed_[static_cast<std::size_t>(r)];
    QString created, rows, fit;
    try {
      const Json p = ModelFileProvenance(key.toStdString(), m.path);
      created = Q(p.GetString("created", ""));
      if (const Json* n = p.Find("rows"); n && n->is_number()) rows = QString::number(n->AsInt());
      fit = ModelSummary::fitShort(key, ModelFileFitJson(key.toStdString(), m.path));
    } catch (const Error& e) {
      fit = tr("unreadable: %1").arg(Q(e.what()));
    }
    installed_table_->setItem(r, 0, ReadOnlyItem(m.version > 0 ? QString::number(m.version) : tr("(legacy)")));
    installed_table_->setItem(r, 1, ReadOnlyItem(m.active ? tr("active") : QString()));
    installed_table_->setItem(r, 2, ReadOnlyItem(m.shipped ? tr("shipped") : tr("lab")));
    installed_table_->setItem(r, 3, ReadOnlyItem(created));
    installed_table_->setItem(r, 4, ReadOnlyItem(rows));
    auto* fit_item = ReadOnlyItem(fit);
    fit_item->setToolTip(Q(m.path));
    installed_table_->setItem(r, 5, fit_item);
    if (m.active) active_row = r;
  }
  installed_table_->resizeColumnsToContents();
  if (active_row >= 0) installed_table_->selectRow(active_row);
}

void ModelsWindow::showInstalledDetails() {
  const auto rows = installed_table_->selectionModel()->selectedRows();
  details_->clear();
  reactivate_button_->setEnabled(false);
  if (rows.isEmpty()) return;
  const InstalledModel& m = installed_.at(static_cast<std::size_t>(rows.front().row()));
  reactivate_button_->setEnabled(!m.active);
  const std::string key = scale().toStdString();
  QStringList lines;
  lines << tr("File: %1").arg(Q(m.path));
  try {
    const Json p = ModelFileProvenance(key, m.path);
    lines << tr("Name: %1").arg(Q(p.GetString("name", "")));
    lines << tr("Created: %1").arg(Q(p.GetString("created", "")));
    lines << tr("Training set: %1").arg(Q(p.GetString("source", "")));
    if (!p.GetString("notes", "").empty()) lines << tr("Notes: %1").arg(Q(p.GetString("notes", "")));
    if (!p.GetString("reproduce", "").empty()) lines << tr("Reproduce: %1").arg(Q(p.GetString("reproduce", "")));
    lines << QString() << ModelSummary::fitText(scale(), ModelFileFitJson(key, m.path));
  } catch (const Error& e) {
    lines << tr("This file is not a usable model: %1").arg(Q(e.what()));
  }
  details_->setPlainText(lines.join(QLatin1Char('\n')));
}

void ModelsWindow::setCrossValidation(int folds, int repeats) {
  folds_spin_->setValue(folds);
  repeats_spin_->setValue(repeats);
}

void ModelsWindow::setWholeGradesOnly(bool whole) { whole_grades_check_->setChecked(whole); }

RefitSettings ModelsWindow::refitSettings() const {
  RefitSettings s;
  s.scale = set_.scale;
  if (IsSmoothnessScale(s.scale)) {
    s.features = model_features_;
    return s;
  }
  s.features = set_.feature_names;
  s.train.scale = PillingScaleOf(s.scale);
  s.train.whole_grades_only = s.scale == "astm" && whole_grades_check_->isChecked();
  s.train.projection.method = projection_;
  s.cv.folds = folds_spin_->value();
  s.cv.repeats = repeats_spin_->value();
  s.cv.seed = s.train.seed;
  return s;
}

JobId ModelsWindow::refit() {
  if (refit_job_ != 0) {
    setStatus(tr("A refit is already running."), true);
    return 0;
  }
  clearCandidate();
  refit_job_ = queue_.Submit(MakeRefitJob(set_, refitSettings()));
  refit_button_->setEnabled(false);
  progress_->setValue(0);
  setStatus(tr("Refitting in the job queue..."), false);
  return refit_job_;
}

JobId ModelsWindow::submitActivation(JobSpec spec) {
  if (activate_job_ != 0) {
    setStatus(tr("An activation is already running."), true);
    return 0;
  }
  activate_job_ = queue_.Submit(std::move(spec));
  activate_button_->setEnabled(false);
  reactivate_button_->setEnabled(false);
  return activate_job_;
}

JobId ModelsWindow::activateCandidate() {
  if (!candidate_) {
    setStatus(tr("Refit first: a model is activated only after its cross-validated error was shown."), true);
    return 0;
  }
  return submitActivation(MakeActivateJob(candidate_, registry_, db_path_.toStdString(), UserName().toStdString()));
}

JobId ModelsWindow::activateInstalled(int row) {
  if (row < 0 || row >= static_cast<int>(installed_.size())) return 0;
  const InstalledModel& m = installed_[static_cast<std::size_t>(row)];
  return submitActivation(MakeReactivateJob(m.scale, m.path, registry_, db_path_.toStdString()));
}

void ModelsWindow::onJobChanged(const JobSnapshot& snapshot) {
  if (snapshot.id == refit_job_) {
    progress_->setValue(static_cast<int>(std::lround(100.0 * snapshot.progress.fraction)));
    progress_->setFormat(Q(snapshot.progress.stage_label) + QStringLiteral(" %p%"));
    if (!IsFinished(snapshot.state)) return;
    refit_job_ = 0;
    refit_button_->setEnabled(true);
    if (snapshot.state == JobState::kDone && snapshot.result) {
      candidate_ = std::any_cast<std::shared_ptr<const ModelCandidate>>(*snapshot.result);
      candidate_text_->setPlainText(ModelSummary::fitText(Q(candidate_->scale), candidate_->fit));
      activate_button_->setEnabled(true);
      progress_->setValue(100);
      setStatus(tr("Refitted from %n specimen(s). Check the error above; the active model stays until you activate "
                   "the new one.",
                   nullptr, static_cast<int>(candidate_->rows.size())),
                false);
      emit refitFinished(true);
    } else {
      clearCandidate();
      progress_->setValue(0);
      setStatus(snapshot.state == JobState::kCancelled
                    ? tr("Refit cancelled; the active model stays active.")
                    : tr("Cannot refit: %1 The active model stays active.").arg(Q(snapshot.error)),
                true);
      emit refitFinished(false);
    }
    return;
  }
  if (snapshot.id == activate_job_ && IsFinished(snapshot.state)) {
    activate_job_ = 0;
    if (snapshot.state == JobState::kDone && snapshot.result) {
      const auto result = std::any_cast<ActivationResult>(*snapshot.result);
      clearCandidate();
      refreshInstalled();
      setStatus(tr("Version %1 is active for new grades (%2); the previous model stays installed and can be "
                   "activated again.")
                    .arg(result.model.version)
                    .arg(Q(result.model.path)),
                false);
      emit activationFinished(true);
    } else {
      activate_button_->setEnabled(candidate_ != nullptr);
      refreshInstalled();
      setStatus(tr("Not activated: %1 The active model stays active.").arg(Q(snapshot.error)), true);
      emit activationFinished(false);
    }
  }
}

void ModelsWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void ModelsWindow::retranslateUi() {
  setWindowTitle(tr("Grade Models"));
  scale_label_->setText(tr("Grade scale:"));
  installed_group_->setTitle(tr("Installed models"));
  installed_table_->setHorizontalHeaderLabels(
      {tr("Version"), tr("State"), tr("Origin"), tr("Created"), tr("Training rows"), tr("Fit")});
  reactivate_button_->setText(tr("Activate selected version"));
  training_group_->setTitle(tr("Training set"));
  history_button_->setText(tr("Add from history..."));
  csv_button_->setText(tr("Import CSV..."));
  current_set_button_->setText(tr("Add active model's set"));
  remove_button_->setText(tr("Remove selected"));
  folds_label_->setText(tr("Folds:"));
  repeats_label_->setText(tr("Repeats:"));
  whole_grades_check_->setText(tr("Whole grades only"));
  refit_button_->setText(tr("Refit"));
  candidate_group_->setTitle(tr("New model (not active)"));
  activate_button_->setText(tr("Activate new model"));
  if (!candidate_) clearCandidate();
  rebuildTrainingTable();
}

}  // namespace fabricqa::ui
