#pragma once
// The links between the capture session, the results panel and the history browser that the
// main window does not need to know about: re-grades asked from the history, the manager's export
// dialog, and the repeatability study view when a study ends or is opened from the history.
#include <QObject>
#include <QPointer>

#include "core/jobs/job_queue.h"

class QWidget;

namespace fabricqa::ui {

class CaptureSession;
class ExportDialog;
class HistoryPanel;
class JobEventBridge;
class RepeatabilityDialog;
class ResultPanel;

class WorkflowLinks : public QObject {
  Q_OBJECT

 public:
  // All must outlive this object; `window` parents the dialogs.
  WorkflowLinks(JobQueue& queue, JobEventBridge& events, CaptureSession& session, ResultPanel& results,
                HistoryPanel& history, QWidget* window);

  ExportDialog* exportDialog() const;  // the open export dialog, or null
  RepeatabilityDialog* repeatabilityDialog() const;
  void openStudy(const QString& study, const QString& db_path);

 private:
  JobQueue& queue_;
  JobEventBridge& events_;
  CaptureSession& session_;
  ResultPanel& results_;
  HistoryPanel& history_;
  QWidget* window_;
  QPointer<ExportDialog> export_dialog_;
  QPointer<RepeatabilityDialog> study_dialog_;
};

}  // namespace fabricqa::ui
