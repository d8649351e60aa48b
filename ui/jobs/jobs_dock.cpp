#include "ui/jobs/jobs_dock.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "core/common/log.h"
#include "ui/jobs/job_cancel_delegate.h"
#include "ui/jobs/job_progress_delegate.h"
#include "ui/jobs/job_table_model.h"

namespace fabricqa::ui {

JobsDock::JobsDock(JobTableModel* model, JobQueue& queue, QWidget* parent)
    : QDockWidget(parent), model_(model), queue_(queue) {
  setObjectName(QStringLiteral("jobsDock"));
  auto* content = new QWidget(this);
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(4, 4, 4, 4);

  view_ = new QTableView(content);
  view_->setObjectName(QStringLiteral("jobsView"));
  view_->setModel(model_);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->setAlternatingRowColors(true);
  view_->setWordWrap(false);
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 12);
  view_->setItemDelegateForColumn(JobTableModel::kProgress, new JobProgressDelegate(view_));
  cancel_delegate_ = new JobCancelDelegate(view_);
  view_->setItemDelegateForColumn(JobTableModel::kCancel, cancel_delegate_);
  QHeaderView* header = view_->horizontalHeader();
  header->setStretchLastSection(true);
  header->resizeSection(JobTableModel::kName, 150);
  header->resizeSection(JobTableModel::kStage, 200);
  header->resizeSection(JobTableModel::kProgress, 130);
  header->resizeSection(JobTableModel::kElapsed, 70);
  header->resizeSection(JobTableModel::kState, 80);
  header->resizeSection(JobTableModel::kCancel, 80);
  layout->addWidget(view_);

  auto* buttons = new QHBoxLayout;
  buttons->addStretch();
  clear_button_ = new QPushButton(content);
  clear_button_->setObjectName(QStringLiteral("clearFinishedButton"));
  buttons->addWidget(clear_button_);
  layout->addLayout(buttons);
  setWidget(content);

  connect(cancel_delegate_, &JobCancelDelegate::cancelRequested, this, [this](JobId id) {
    if (queue_.Cancel(id)) FQA_LOG_INFO << "cancel requested for job " << id;
  });
  connect(clear_button_, &QPushButton::clicked, model_, &JobTableModel::removeFinished);
  // New rows scroll into view so a job the user just started is visible.
  connect(model_, &QAbstractItemModel::rowsInserted, view_, [this](const QModelIndex&, int, int last) {
    view_->scrollTo(model_->index(last, 0));
  });
  retranslateUi();
}

void JobsDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDockWidget::changeEvent(event);
}

void JobsDock::retranslateUi() {
  setWindowTitle(tr("Jobs"));
  clear_button_->setText(tr("Clear finished"));
  model_->retranslate();
}

}  // namespace fabricqa::ui
