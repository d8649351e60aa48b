#pragma once
// The manager's export: a date range, a lot and a method -> one PDF summary report and a CSV of
// the matching specimens. The query and both files are written by a job in the queue (never on
// the GUI thread); the dialog follows it through the job snapshots and says how it ended, with a
// clear message when nothing matches.
#include <QDialog>

#include "core/jobs/job_queue.h"
#include "core/report/pdf_report.h"
#include "core/store/records.h"

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPushButton;

namespace fabricqa::ui {

class JobEventBridge;

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  // `queue` and `events` must outlive the dialog.
  ExportDialog(JobQueue& queue, JobEventBridge& events, QString db_path, ReportOptions report,
               const ResultQuery& initial, QWidget* parent = nullptr);

  ResultQuery query() const;
  void setQuery(const ResultQuery& query);
  void setOutput(const QString& folder, const QString& base_name);
  QString pdfPath() const;
  QString csvPath() const;
  // Queues the export job; false (and why in the dialog) when the form is incomplete.
  bool startExport();
  bool running() const { return job_ != 0; }
  QString statusText() const;

  // "lot L, method M, 2026-01-01 to 2026-01-31": what the report says it covers.
  static std::string DescribeSelection(const ResultQuery& query);

 signals:
  void exportFinished(bool ok, const QString& message);

 private:
  void onJobChanged(const JobSnapshot& snapshot);
  void setStatus(const QString& text, bool error);

  JobQueue& queue_;
  QString db_path_;
  ReportOptions report_;
  JobId job_ = 0;
  QCheckBox* from_check_;
  QDateEdit* from_date_;
  QCheckBox* to_check_;
  QDateEdit* to_date_;
  QLineEdit* lot_edit_;
  QComboBox* method_combo_;
  QLineEdit* folder_edit_;
  QLineEdit* name_edit_;
  QPushButton* export_button_;
  QLabel* status_;
};

}  // namespace fabricqa::ui
