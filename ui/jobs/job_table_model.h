#pragma once
// One row per job, newest last, fed with the snapshots JobEventBridge delivers on the GUI thread.
// Running rows tick their elapsed time twice a second.
#include <QAbstractTableModel>
#include <QTimer>

#include <vector>

#include "core/jobs/job.h"

namespace fabricqa::ui {

class JobTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kName, kStage, kProgress, kElapsed, kState, kCancel, kError, kColumnCount };
  enum Role {
    kJobIdRole = Qt::UserRole + 1,
    kProgressRole,     // double 0..1 over the whole job
    kStateRole,        // int(JobState)
    kCancellableRole,  // bool: queued or running
  };
  struct Summary {
    int queued = 0, running = 0, done = 0, failed = 0, cancelled = 0;
  };

  explicit JobTableModel(QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  void upsert(const JobSnapshot& snapshot);
  int rowOf(JobId id) const;  // -1 if unknown
  const JobSnapshot& jobAt(int row) const { return jobs_.at(static_cast<std::size_t>(row)); }
  void removeFinished();
  Summary summary() const;
  // Header and state texts are translated; views call this on QEvent::LanguageChange.
  void retranslate();

  static QString stateText(JobState state);
  static QString elapsedText(double elapsed_ms);

  // Finished rows beyond this are dropped, oldest first.
  static constexpr int kMaxRows = 500;

 signals:
  void summaryChanged();

 private:
  void tickElapsed();
  void trimFinished();

  std::vector<JobSnapshot> jobs_;
  QTimer elapsed_timer_;
};

}  // namespace fabricqa::ui
