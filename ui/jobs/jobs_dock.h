#pragma once
// The Jobs dock: every job the queue has run this session, one row each, with a Cancel button
// while it is unfinished and the error text when it failed.
#include <QDockWidget>

#include "core/jobs/job_queue.h"

class QPushButton;
class QTableView;

namespace fabricqa::ui {

class JobTableModel;
class JobCancelDelegate;

class JobsDock : public QDockWidget {
  Q_OBJECT

 public:
  JobsDock(JobTableModel* model, JobQueue& queue, QWidget* parent = nullptr);

  QTableView* view() const { return view_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

  JobTableModel* model_;
  JobQueue& queue_;
  QTableView* view_;
  QPushButton* clear_button_;
  JobCancelDelegate* cancel_delegate_;
};

}  // namespace fabricqa::ui
