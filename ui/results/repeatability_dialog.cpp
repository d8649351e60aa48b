#include "ui/results/repeatability_dialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/store/results_store.h"

namespace fabricqa::ui {
namespace {

QString Number(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
}

}  // namespace

RepeatabilityDialog::RepeatabilityDialog(QString db_path, QString study, ReportOptions report, QWidget* parent)
    : QDialog(parent), db_path_(std::move(db_path)), study_id_(std::move(study)), report_(std::move(report)) {
  setObjectName(QStringLiteral("repeatabilityDialog"));
  setWindowTitle(tr("Repeatability study %1").arg(study_id_));
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("repeatabilityStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  table_ = new QTableWidget(this);
  table_->setObjectName(QStringLiteral("repeatabilityTable"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->setColumnCount(8);
  table_->setHorizontalHeaderLabels({tr("Quantity"), tr("n"), tr("Mean"), tr("SD"), tr("Range"), tr("CV %"),
                                     tr("R/d2"), tr("r = 2.8 SD")});
  pdf_button_ = new QPushButton(tr("Export PDF..."), this);
  csv_button_ = new QPushButton(tr("Export CSV..."), this);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  buttons->addButton(pdf_button_, QDialogButtonBox::ActionRole);
  buttons->addButton(csv_button_, QDialogButtonBox::ActionRole);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(status_);
  layout->addWidget(table_, 1);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(pdf_button_, &QPushButton::clicked, this, [this] { ask(true); });
  connect(csv_button_, &QPushButton::clicked, this, [this] { ask(false); });
  resize(820, 560);
}

bool RepeatabilityDialog::load() {
  rows_.clear();
  table_->setRowCount(0);
  pdf_button_->setEnabled(false);
  csv_button_->setEnabled(false);
  try {
    auto store = ResultsStore::Open(db_path_.toStdString(), SqliteDb::Mode::kReadOnly);
    ResultQuery query;
    query.study = study_id_.toStdString();
    rows_ = store->Query(query);
    study_ = SummarizeRepeatability(rows_);
  } catch (const Error& e) {
    status_->setText(QString::fromUtf8(e.what()));
    return false;
  }
  std::vector<const SpreadStats*> all;
  for (const auto& s : study_.grades) all.push_back(&s);
  for (const auto& s : study_.features) all.push_back(&s);
  table_->setRowCount(static_cast<int>(all.size()));
  for (int i = 0; i < static_cast<int>(all.size()); ++i) {
    const SpreadStats& s = *all[static_cast<std::size_t>(i)];
    const QString cells[] = {QString::fromStdString(s.name), QString::number(s.n), Number(s.mean, 4),
                             Number(s.sd, 4), Number(s.range, 4), Number(s.cv_percent, 1),
                             Number(s.sd_from_range, 4), Number(s.repeatability_limit, 4)};
    for (int c = 0; c < 8; ++c) table_->setItem(i, c, new QTableWidgetItem(cells[c]));
  }
  table_->resizeColumnsToContents();
  status_->setText(tr("Specimen %1, %n repetition(s), re-placed before each. SD: sample standard deviation "
                      "(the repeatability SD); R/d2: its estimate from the range; r: repeatability limit.",
                      nullptr, study_.repetitions)
                       .arg(QString::fromStdString(study_.specimen_code)));
  pdf_button_->setEnabled(true);
  csv_button_->setEnabled(true);
  return true;
}

QString RepeatabilityDialog::statusText() const { return status_->text(); }

bool RepeatabilityDialog::exportPdf(const QString& path, QString* problem) {
  try {
    WriteRepeatabilityReport(path.toStdString(), study_, rows_, report_);
    return true;
  } catch (const Error& e) {
    if (problem) *problem = QString::fromUtf8(e.what());
    return false;
  }
}

bool RepeatabilityDialog::exportCsv(const QString& path, QString* problem) {
  try {
    WriteRepeatabilityCsv(path.toStdString(), study_);
    return true;
  } catch (const Error& e) {
    if (problem) *problem = QString::fromUtf8(e.what());
    return false;
  }
}

void RepeatabilityDialog::ask(bool pdf) {
  const QString suggested = QDir::home().filePath(study_id_ + (pdf ? QStringLiteral(".pdf") : QStringLiteral(".csv")));
  const QString path = QFileDialog::getSaveFileName(this, pdf ? tr("Export PDF") : tr("Export CSV"), suggested,
                                                    pdf ? tr("PDF (*.pdf)") : tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString problem;
  const bool ok = pdf ? exportPdf(path, &problem) : exportCsv(path, &problem);
  status_->setText(ok ? tr("Written to %1").arg(path) : problem);
}

}  // namespace fabricqa::ui
