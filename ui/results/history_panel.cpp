#include "ui/results/history_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <filesystem>
#include <string>

#include "core/common/error.h"
#include "core/report/result_fields.h"
#include "core/store/results_store.h"
#include "ui/results/result_panel.h"

namespace fabricqa::ui {
namespace {

enum Column { kCaptured, kSpecimen, kLot, kMethod, kSmoothness, kPilling, kFuzzing, kTest, kOperator, kColumnCount };

// The grade filter's scales, in the order of the scale box (index 0 = no grade filter).
enum GradeFilter { kAnyGrade, kSmoothnessGrade, kPillingGrade, kFuzzingGrade };

// The standards a scale's grades are stored under: pilling under the specimen's method.
std::vector<std::string> StandardsOf(int filter) {
  switch (filter) {
    case kSmoothnessGrade: return {kSmoothnessStandard};
    case kPillingGrade: return {"ASTM D3512", "ASTM D4970", "ISO 12945"};
    case kFuzzingGrade: return {kFuzzingStandard};
    default: return {};
  }
}

}  // namespace

HistoryPanel::HistoryPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("historyPanel"));
  from_check_ = new QCheckBox(this);
  from_date_ = new QDateEdit(QDate::currentDate().addMonths(-1), this);
  from_date_->setCalendarPopup(true);
  from_date_->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
  to_check_ = new QCheckBox(this);
  to_date_ = new QDateEdit(QDate::currentDate(), this);
  to_date_->setCalendarPopup(true);
  to_date_->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
  lot_label_ = new QLabel(this);
  lot_edit_ = new QLineEdit(this);
  lot_edit_->setObjectName(QStringLiteral("historyLotEdit"));
  specimen_label_ = new QLabel(this);
  specimen_edit_ = new QLineEdit(this);
  specimen_edit_->setObjectName(QStringLiteral("historySpecimenEdit"));
  method_label_ = new QLabel(this);
  method_combo_ = new QComboBox(this);
  method_combo_->addItem(QString());
  method_combo_->addItems({QStringLiteral("AATCC TM124"), QStringLiteral("ASTM D3512"), QStringLiteral("ASTM D4970"),
                           QStringLiteral("ISO 12945")});
  grade_label_ = new QLabel(this);
  grade_scale_combo_ = new QComboBox(this);
  grade_scale_combo_->setObjectName(QStringLiteral("historyGradeScaleCombo"));
  grade_scale_combo_->addItems({QString(), QString(), QString(), QString()});  // texts in retranslateUi
  grade_min_combo_ = new QComboBox(this);
  grade_min_combo_->setObjectName(QStringLiteral("historyGradeMinCombo"));
  grade_to_label_ = new QLabel(this);
  grade_max_combo_ = new QComboBox(this);
  grade_max_combo_->setObjectName(QStringLiteral("historyGradeMaxCombo"));
  search_button_ = new QPushButton(this);
  search_button_->setObjectName(QStringLiteral("historySearchButton"));
  regrade_button_ = new QPushButton(this);
  regrade_button_->setObjectName(QStringLiteral("historyRegradeButton"));
  study_button_ = new QPushButton(this);
  study_button_->setObjectName(QStringLiteral("historyStudyButton"));
  export_button_ = new QPushButton(this);
  export_button_->setObjectName(QStringLiteral("historyExportButton"));
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("historyStatus"));
  status_->setWordWrap(true);
  table_ = new QTableWidget(this);
  table_->setObjectName(QStringLiteral("historyTable"));
  table_->setColumnCount(kColumnCount);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);

  auto* filters = new QHBoxLayout;
  filters->addWidget(from_check_);
  filters->addWidget(from_date_);
  filters->addWidget(to_check_);
  filters->addWidget(to_date_);
  filters->addWidget(lot_label_);
  filters->addWidget(lot_edit_);
  filters->addWidget(specimen_label_);
  filters->addWidget(specimen_edit_);
  filters->addWidget(method_label_);
  filters->addWidget(method_combo_);
  auto* grade_filter = new QHBoxLayout;
  grade_filter->addWidget(grade_label_);
  grade_filter->addWidget(grade_scale_combo_);
  grade_filter->addWidget(grade_min_combo_);
  grade_filter->addWidget(grade_to_label_);
  grade_filter->addWidget(grade_max_combo_);
  grade_filter->addStretch(1);
  grade_filter->addWidget(search_button_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(filters);
  layout->addLayout(grade_filter);
  auto* actions = new QHBoxLayout;
  actions->addWidget(regrade_button_);
  actions->addWidget(study_button_);
  actions->addStretch(1);
  actions->addWidget(export_button_);
  layout->addLayout(actions);
  layout->addWidget(status_);
  layout->addWidget(table_, 1);

  connect(search_button_, &QPushButton::clicked, this, [this] { refresh(); });
  connect(grade_scale_combo_, &QComboBox::currentIndexChanged, this, [this] { fillGradeRange(); });
  connect(lot_edit_, &QLineEdit::returnPressed, this, [this] { refresh(); });
  connect(specimen_edit_, &QLineEdit::returnPressed, this, [this] { refresh(); });
  connect(table_, &QTableWidget::cellActivated, this, [this](int row, int) { openRow(row); });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) { openRow(row); });
  connect(regrade_button_, &QPushButton::clicked, this, [this] { regradeRow(selectedRow()); });
  connect(study_button_, &QPushButton::clicked, this, [this] { openStudyOfRow(selectedRow()); });
  connect(export_button_, &QPushButton::clicked, this, &HistoryPanel::requestExport);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    const int row = selectedRow();
    regrade_button_->setEnabled(row >= 0);
    study_button_->setEnabled(row >= 0 && !rows_[static_cast<std::size_t>(row)].capture.study.empty());
  });
  regrade_button_->setEnabled(false);
  study_button_->setEnabled(false);
  retranslateUi();
  fillGradeRange();
}

void HistoryPanel::fillGradeRange() {
  const std::vector<std::string> standards = StandardsOf(grade_scale_combo_->currentIndex());
  const std::vector<double> grades = standards.empty() ? std::vector<double>{} : GradesOfStandard(standards.front());
  for (QComboBox* box : {grade_min_combo_, grade_max_combo_}) {
    box->clear();
    for (double grade : grades) box->addItem(FormatGrade(standards.front(), grade), grade);
    box->setEnabled(!grades.empty());
  }
  // The whole scale until the operator narrows it: "has a fuzzing grade" is a filter already.
  if (!grades.empty()) grade_max_combo_->setCurrentIndex(grade_max_combo_->count() - 1);
}

void HistoryPanel::setDatabase(const QString& db_path) { db_path_ = db_path; }

ResultQuery HistoryPanel::query() const {
  ResultQuery q;
  if (from_check_->isChecked()) q.from_date = from_date_->date().toString(Qt::ISODate).toStdString();
  if (to_check_->isChecked()) q.to_date = to_date_->date().toString(Qt::ISODate).toStdString();
  q.lot = lot_edit_->text().trimmed().toStdString();
  q.specimen_code = specimen_edit_->text().trimmed().toStdString();
  if (method_combo_->currentIndex() > 0) q.test_method = method_combo_->currentText().toStdString();
  q.grade_standards = StandardsOf(grade_scale_combo_->currentIndex());
  if (!q.grade_standards.empty() && grade_min_combo_->count() > 0) {
    const double a = grade_min_combo_->currentData().toDouble();
    const double b = grade_max_combo_->currentData().toDouble();
    q.grade_min = std::min(a, b);
    q.grade_max = std::max(a, b);
  }
  return q;
}

bool HistoryPanel::refresh() {
  rows_.clear();
  table_->setRowCount(0);
  std::error_code ec;
  if (!std::filesystem::exists(db_path_.toStdString(), ec)) {
    status_->setText(tr("No results yet: %1 does not exist.").arg(db_path_));
    return true;
  }
  try {
    auto store = ResultsStore::Open(db_path_.toStdString(), SqliteDb::Mode::kReadOnly);
    rows_ = store->Query(query());
  } catch (const Error& e) {
    status_->setText(QString::fromUtf8(e.what()));
    return false;
  }
  // Newest first: the operator looks for what was just measured.
  std::stable_sort(rows_.begin(), rows_.end(), [](const ResultRow& a, const ResultRow& b) {
    return a.capture.captured_utc > b.capture.captured_utc;
  });
  table_->setRowCount(static_cast<int>(rows_.size()));
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    const ResultRow& r = rows_[static_cast<std::size_t>(i)];
    auto text = [&](int column, const std::string& value) {
      table_->setItem(i, column, new QTableWidgetItem(QString::fromStdString(value)));
    };
    text(kCaptured, r.capture.captured_utc);
    text(kSpecimen, r.specimen.code);
    text(kLot, r.specimen.lot);
    text(kMethod, r.specimen.test_method);
    text(kOperator, r.specimen.operator_name);
    text(kTest, !r.test_code.empty() ? r.test_code : r.capture.study);
    auto grade = [&](int column, const std::string& standard, const GradeView& view) {
      if (!view.present) return;
      QString shown = FormatGrade(standard, view.effective);
      if (view.effective != view.measured) shown += tr(" (overridden)");
      table_->setItem(i, column, new QTableWidgetItem(shown));
    };
    for (const GradeRecord& g : r.measurement.grades) {
      if (IsFuzzingStandard(g.standard)) continue;
      grade(g.standard == kSmoothnessStandard ? kSmoothness : kPilling, g.standard, GradeOf(r, g.standard));
    }
    // Also the fuzzing grade of rows stored before it had a grade record of its own (in result.json).
    grade(kFuzzing, kFuzzingStandard, FuzzingGradeOf(r));
  }
  table_->resizeColumnsToContents();
  status_->setText(tr("%n result(s) in %1", nullptr, static_cast<int>(rows_.size())).arg(db_path_));
  return true;
}

void HistoryPanel::openRow(int index) {
  if (index < 0 || index >= static_cast<int>(rows_.size())) return;
  emit rowOpened(rows_[static_cast<std::size_t>(index)], db_path_);
}

int HistoryPanel::selectedRow() const {
  const auto selected = table_->selectionModel()->selectedRows();
  if (selected.isEmpty()) return -1;
  const int row = selected.front().row();
  return row < static_cast<int>(rows_.size()) ? row : -1;
}

void HistoryPanel::requestExport() {
  ResultQuery q = query();
  q.specimen_code.clear();  // the manager's report covers a range, not one specimen
  emit exportRequested(q);
}

void HistoryPanel::setStatus(const QString& text) { status_->setText(text); }

void HistoryPanel::regradeRow(int index) {
  if (index < 0 || index >= static_cast<int>(rows_.size())) return;
  const ResultRow& row = rows_[static_cast<std::size_t>(index)];
  emit regradeRequested(row.capture.id, QString::fromStdString(row.specimen.code));
}

void HistoryPanel::openStudyOfRow(int index) {
  if (index < 0 || index >= static_cast<int>(rows_.size())) return;
  const ResultRow& row = rows_[static_cast<std::size_t>(index)];
  if (row.capture.study.empty()) return;
  emit studyRequested(QString::fromStdString(row.capture.study), db_path_);
}

void HistoryPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void HistoryPanel::retranslateUi() {
  from_check_->setText(tr("From"));
  to_check_->setText(tr("to"));
  lot_label_->setText(tr("Lot:"));
  specimen_label_->setText(tr("Specimen:"));
  method_label_->setText(tr("Method:"));
  method_combo_->setItemText(0, tr("any"));
  grade_label_->setText(tr("Grade:"));
  grade_scale_combo_->setItemText(kAnyGrade, tr("any"));
  grade_scale_combo_->setItemText(kSmoothnessGrade, tr("Smoothness (AATCC TM124)"));
  grade_scale_combo_->setItemText(kPillingGrade, tr("Pilling"));
  grade_scale_combo_->setItemText(kFuzzingGrade, tr("Fuzzing (Cotton Inc.)"));
  grade_scale_combo_->setToolTip(tr("Only results with a grade of this scale in the range on the right"));
  grade_to_label_->setText(tr("to"));
  search_button_->setText(tr("Search"));
  regrade_button_->setText(tr("Re-grade with current model"));
  regrade_button_->setToolTip(tr("Grades the selected capture again; its earlier result is kept."));
  study_button_->setText(tr("Repeatability study..."));
  export_button_->setText(tr("Export report..."));
  export_button_->setToolTip(tr("One PDF summary report and a CSV of the date range, lot and method chosen"));
  table_->setHorizontalHeaderLabels({tr("Captured (UTC)"), tr("Specimen"), tr("Lot"), tr("Method"), tr("Smoothness"),
                                     tr("Pilling"), tr("Fuzzing"), tr("Test / study"), tr("Operator")});
}

}  // namespace fabricqa::ui
