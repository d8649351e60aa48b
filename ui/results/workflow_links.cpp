#include "ui/results/workflow_links.h"

#include "core/common/error.h"
#include "ui/capture/capture_session.h"
#include "ui/results/export_dialog.h"
#include "ui/results/history_panel.h"
#include "ui/results/repeatability_dialog.h"
#include "ui/results/result_panel.h"

namespace fabricqa::ui {

WorkflowLinks::WorkflowLinks(JobQueue& queue, JobEventBridge& events, CaptureSession& session, ResultPanel& results,
                             HistoryPanel& history, QWidget* window)
    : QObject(window), queue_(queue), events_(events), session_(session), results_(results), history_(history),
      window_(window) {
  setObjectName(QStringLiteral("workflowLinks"));
  connect(&history_, &HistoryPanel::regradeRequested, this, [this](qint64 capture_id, const QString& code) {
    try {
      session_.regrade(capture_id, code.toStdString());
      history_.setStatus(tr("Re-grading %1 with the current model (the earlier result is kept); see the Jobs dock.")
                             .arg(code));
    } catch (const Error& e) {
      history_.setStatus(QString::fromUtf8(e.what()));
    }
  });
  connect(&history_, &HistoryPanel::exportRequested, this, [this](const ResultQuery& query) {
    if (!export_dialog_) {
      export_dialog_ = new ExportDialog(queue_, events_, QString::fromStdString(session_.dbPath()),
                                        results_.reportOptions(), query, window_);
      export_dialog_->setAttribute(Qt::WA_DeleteOnClose);
    } else {
      export_dialog_->setQuery(query);
    }
    export_dialog_->show();
    export_dialog_->raise();
  });
  connect(&history_, &HistoryPanel::studyRequested, this, &WorkflowLinks::openStudy);
  connect(&session_, &CaptureSession::studyFinished, this, [this](const QString& study, const QString& db_path, int) {
    history_.refresh();
    openStudy(study, db_path);
  });
}

ExportDialog* WorkflowLinks::exportDialog() const { return export_dialog_.data(); }
RepeatabilityDialog* WorkflowLinks::repeatabilityDialog() const { return study_dialog_.data(); }

void WorkflowLinks::openStudy(const QString& study, const QString& db_path) {
  if (study_dialog_) study_dialog_->close();
  study_dialog_ = new RepeatabilityDialog(db_path, study, results_.reportOptions(), window_);
  study_dialog_->setAttribute(Qt::WA_DeleteOnClose);
  study_dialog_->load();
  study_dialog_->show();
}

}  // namespace fabricqa::ui
