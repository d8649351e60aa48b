#include "ui/results/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <filesystem>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/report/csv_report.h"
#include "core/store/results_store.h"
#include "ui/capture/capture_panel.h"
#include "ui/jobs/job_event_bridge.h"

namespace fabricqa::ui {

std::string ExportDialog::DescribeSelection(const ResultQuery& q) {
  std::string out;
  auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (!q.lot.empty()) add("lot " + q.lot);
  if (!q.test_method.empty()) add("method " + q.test_method);
  if (!q.from_date.empty() || !q.to_date.empty()) {
    add((q.from_date.empty() ? std::string("the start") : q.from_date) + " to " +
        (q.to_date.empty() ? std::string("today") : q.to_date));
  }
  return out.empty() ? std::string("all stored results") : out;
}

ExportDialog::ExportDialog(JobQueue& queue, JobEventBridge& events, QString db_path, ReportOptions report,
                           const ResultQuery& initial, QWidget* parent)
    : QDialog(parent), queue_(queue), db_path_(std::move(db_path)), report_(std::move(report)) {
  setObjectName(QStringLiteral("exportDialog"));
  setWindowTitle(tr("Export report"));
  from_check_ = new QCheckBox(tr("From"), this);
  from_date_ = new QDateEdit(QDate::currentDate().addMonths(-1), this);
  to_check_ = new QCheckBox(tr("to"), this);
  to_date_ = new QDateEdit(QDate::currentDate(), this);
  for (QDateEdit* d : {from_date_, to_date_}) {
    d->setCalendarPopup(true);
    d->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
  }
  lot_edit_ = new QLineEdit(this);
  lot_edit_->setObjectName(QStringLiteral("exportLotEdit"));
  method_combo_ = new QComboBox(this);
  method_combo_->addItem(tr("any"));
  method_combo_->addItems(CapturePanel::testMethods());
  folder_edit_ = new QLineEdit(QDir::homePath(), this);
  folder_edit_->setObjectName(QStringLiteral("exportFolderEdit"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  name_edit_ = new QLineEdit(QStringLiteral("fabricqa-summary-%1").arg(QDate::currentDate().toString(Qt::ISODate)), this);
  name_edit_->setObjectName(QStringLiteral("exportNameEdit"));
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("exportStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* dates = new QHBoxLayout;
  dates->addWidget(from_check_);
  dates->addWidget(from_date_);
  dates->addWidget(to_check_);
  dates->addWidget(to_date_);
  dates->addStretch(1);
  auto* folder = new QHBoxLayout;
  folder->addWidget(folder_edit_, 1);
  folder->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Date range:"), dates);
  form->addRow(tr("Lot:"), lot_edit_);
  form->addRow(tr("Method:"), method_combo_);
  form->addRow(tr("Folder:"), folder);
  form->addRow(tr("File name (.pdf and .csv):"), name_edit_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  export_button_ = buttons->addButton(tr("Export"), QDialogButtonBox::ActionRole);
  export_button_->setObjectName(QStringLiteral("exportStartButton"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(status_);
  layout->addWidget(buttons);

  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(export_button_, &QPushButton::clicked, this, [this] { startExport(); });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export to folder"), folder_edit_->text());
    if (!dir.isEmpty()) folder_edit_->setText(dir);
  });
  connect(&events, &JobEventBridge::jobChanged, this, &ExportDialog::onJobChanged);
  setQuery(initial);
  resize(560, sizeHint().height());
}

ResultQuery ExportDialog::query() const {
  ResultQuery q;
  if (from_check_->isChecked()) q.from_date = from_date_->date().toString(Qt::ISODate).toStdString();
  if (to_check_->isChecked()) q.to_date = to_date_->date().toString(Qt::ISODate).toStdString();
  q.lot = lot_edit_->text().trimmed().toStdString();
  if (method_combo_->currentIndex() > 0) q.test_method = method_combo_->currentText().toStdString();
  return q;
}

void ExportDialog::setQuery(const ResultQuery& q) {
  from_check_->setChecked(!q.from_date.empty());
  if (!q.from_date.empty()) from_date_->setDate(QDate::fromString(QString::fromStdString(q.from_date), Qt::ISODate));
  to_check_->setChecked(!q.to_date.empty());
  if (!q.to_date.empty()) to_date_->setDate(QDate::fromString(QString::fromStdString(q.to_date), Qt::ISODate));
  lot_edit_->setText(QString::fromStdString(q.lot));
  const int method = method_combo_->findText(QString::fromStdString(q.test_method));
  method_combo_->setCurrentIndex(q.test_method.empty() || method < 0 ? 0 : method);
}

void ExportDialog::setOutput(const QString& folder, const QString& base_name) {
  folder_edit_->setText(folder);
  name_edit_->setText(base_name);
}

QString ExportDialog::pdfPath() const { return QDir(folder_edit_->text()).filePath(name_edit_->text().trimmed() + QStringLiteral(".pdf")); }
QString ExportDialog::csvPath() const { return QDir(folder_edit_->text()).filePath(name_edit_->text().trimmed() + QStringLiteral(".csv")); }
QString ExportDialog::statusText() const { return status_->text(); }

void ExportDialog::setStatus(const QString& text, bool error) {
  status_->setStyleSheet(error ? QStringLiteral("color: #b00020; font-weight: bold;") : QString());
  status_->setText(text);
}

bool ExportDialog::startExport() {
  if (job_ != 0) return false;
  if (name_edit_->text().trimmed().isEmpty() || folder_edit_->text().trimmed().isEmpty()) {
    setStatus(tr("Choose a folder and a file name first."), true);
    return false;
  }
  const ResultQuery q = query();
  if (!q.from_date.empty() && !q.to_date.empty() && q.from_date > q.to_date) {
    setStatus(tr("The date range ends before it starts."), true);
    return false;
  }
  auto rows = std::make_shared<std::vector<ResultRow>>();
  const std::string db = db_path_.toStdString(), pdf = pdfPath().toStdString(), csv = csvPath().toStdString();
  const std::string selection = DescribeSelection(q);
  JobSpec spec;
  spec.name = tr("Export report (%1)").arg(QString::fromStdString(selection)).toStdString();
  spec.priority = JobPriority::kAnalysis;
  spec.stages.push_back({"query", 1, [db, q, rows, selection](JobContext&) {
                           std::error_code ec;
                           if (!std::filesystem::exists(db, ec)) {
                             ThrowBadInput("no results are stored yet ('" + db + "' does not exist); nothing to report");
                           }
                           *rows = ResultsStore::Open(db, SqliteDb::Mode::kReadOnly)->Query(q);
                           if (rows->empty()) {
                             ThrowBadInput("no graded specimens match " + selection +
                                           "; nothing to report (widen the date range or check the lot and method)");
                           }
                         }});
  spec.stages.push_back({"summary PDF", 3, [rows, pdf, selection, report = report_](JobContext&) {
                           WriteSummaryReport(pdf, *rows, selection, report);
                         }});
  spec.stages.push_back({"CSV", 1, [rows, csv](JobContext& ctx) {
                           WriteResultsCsv(csv, *rows);
                           ctx.result() = rows->size();
                         }});
  job_ = queue_.Submit(std::move(spec));
  export_button_->setEnabled(false);
  setStatus(tr("Exporting %1 (see the Jobs dock)...").arg(QString::fromStdString(selection)), false);
  return true;
}

void ExportDialog::onJobChanged(const JobSnapshot& snapshot) {
  if (job_ == 0 || snapshot.id != job_ || !IsFinished(snapshot.state)) return;
  job_ = 0;
  export_button_->setEnabled(true);
  if (snapshot.state == JobState::kDone) {
    std::size_t count = 0;
    if (snapshot.result) {
      if (const auto* n = std::any_cast<std::size_t>(snapshot.result.get())) count = *n;
    }
    const QString message = tr("%n specimen(s) exported to %1 and %2", nullptr, static_cast<int>(count))
                                .arg(pdfPath(), csvPath());
    FQA_LOG_INFO << message.toStdString();
    setStatus(message, false);
    emit exportFinished(true, message);
    return;
  }
  const QString message = snapshot.state == JobState::kCancelled ? tr("The export was cancelled.")
                                                                 : QString::fromStdString(snapshot.error);
  setStatus(message, true);
  emit exportFinished(false, message);
}

}  // namespace fabricqa::ui
