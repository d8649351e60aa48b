#include "ui/jobs/job_table_model.h"

#include <QBrush>
#include <QColor>
#include <QLocale>

#include <algorithm>

namespace fabricqa::ui {

JobTableModel::JobTableModel(QObject* parent) : QAbstractTableModel(parent) {
  elapsed_timer_.setInterval(500);
  connect(&elapsed_timer_, &QTimer::timeout, this, &JobTableModel::tickElapsed);
}

int JobTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(jobs_.size());
}

int JobTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QString JobTableModel::stateText(JobState state) {
  switch (state) {
    case JobState::kQueued: return tr("Queued");
    case JobState::kRunning: return tr("Running");
    case JobState::kDone: return tr("Done");
    case JobState::kCancelled: return tr("Cancelled");
    case JobState::kFailed: return tr("Failed");
  }
  return {};
}

QString JobTableModel::elapsedText(double elapsed_ms) {
  const double seconds = std::max(0.0, elapsed_ms) / 1000.0;
  if (seconds < 60.0) return tr("%1 s").arg(QLocale().toString(seconds, 'f', 1));
  const int whole = static_cast<int>(seconds);
  return QStringLiteral("%1:%2").arg(whole / 60).arg(whole % 60, 2, 10, QLatin1Char('0'));
}

QVariant JobTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const JobSnapshot& job = jobAt(index.row());
  switch (role) {
    case kJobIdRole: return QVariant::fromValue<qulonglong>(job.id);
    case kProgressRole: return job.progress.fraction;
    case kStateRole: return static_cast<int>(job.state);
    case kCancellableRole: return !IsFinished(job.state);
    default: break;
  }
  const QString stage = QString::fromStdString(job.progress.stage_label);
  const QString error = QString::fromStdString(job.error);
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case kName: return QString::fromStdString(job.name);
      case kStage:
        if (job.progress.stage_count <= 0) return stage;
        return tr("%1/%2 %3")
            .arg(std::min(job.progress.stage_index + 1, job.progress.stage_count))
            .arg(job.progress.stage_count)
            .arg(stage);
      case kProgress: return QStringLiteral("%1%").arg(qRound(job.progress.fraction * 100.0));
      case kElapsed: return elapsedText(job.elapsed_ms());
      case kState: return stateText(job.state);
      case kCancel: return IsFinished(job.state) ? QVariant() : QVariant(tr("Cancel"));
      case kError: return job.state == JobState::kDone ? QString() : error;
      default: return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    if (index.column() == kError && !error.isEmpty()) return error;
    if (index.column() == kStage && !job.progress.message.empty()) {
      return QString::fromStdString(job.progress.message);
    }
    return {};
  }
  if (role == Qt::ForegroundRole && (index.column() == kError || index.column() == kState)) {
    if (job.state == JobState::kFailed) return QBrush(QColor(0xc0, 0x1c, 0x28));
    if (job.state == JobState::kCancelled) return QBrush(QColor(0x86, 0x5e, 0x3c));
  }
  return {};
}

QVariant JobTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kName: return tr("Job");
    case kStage: return tr("Stage");
    case kProgress: return tr("Progress");
    case kElapsed: return tr("Elapsed");
    case kState: return tr("State");
    case kCancel: return QString();
    case kError: return tr("Error");
    default: return {};
  }
}

int JobTableModel::rowOf(JobId id) const {
  for (std::size_t i = 0; i < jobs_.size(); ++i) {
    if (jobs_[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

void JobTableModel::upsert(const JobSnapshot& snapshot) {
  const int row = rowOf(snapshot.id);
  if (row >= 0) {
    jobs_[static_cast<std::size_t>(row)] = snapshot;
    emit dataChanged(index(row, 0), index(row, kColumnCount - 1));
  } else {
    const int new_row = rowCount();
    beginInsertRows({}, new_row, new_row);
    jobs_.push_back(snapshot);
    endInsertRows();
    trimFinished();
  }
  const bool any_running = std::any_of(jobs_.begin(), jobs_.end(), [](const JobSnapshot& j) {
    return j.state == JobState::kRunning;
  });
  if (any_running && !elapsed_timer_.isActive()) elapsed_timer_.start();
  if (!any_running) elapsed_timer_.stop();
  emit summaryChanged();
}

void JobTableModel::removeFinished() {
  for (int row = rowCount() - 1; row >= 0; --row) {
    if (!IsFinished(jobAt(row).state)) continue;
    beginRemoveRows({}, row, row);
    jobs_.erase(jobs_.begin() + row);
    endRemoveRows();
  }
  emit summaryChanged();
}

void JobTableModel::trimFinished() {
  int excess = rowCount() - kMaxRows;
  for (int row = 0; row < rowCount() && excess > 0;) {
    if (IsFinished(jobAt(row).state)) {
      beginRemoveRows({}, row, row);
      jobs_.erase(jobs_.begin() + row);
      endRemoveRows();
      --excess;
    } else {
      ++row;
    }
  }
}

JobTableModel::Summary JobTableModel::summary() const {
  Summary s;
  for (const auto& job : jobs_) {
    switch (job.state) {
      case JobState::kQueued: ++s.queued; break;
      case JobState::kRunning: ++s.running; break;
      case JobState::kDone: ++s.done; break;
      case JobState::kFailed: ++s.failed; break;
      case JobState::kCancelled: ++s.cancelled; break;
    }
  }
  return s;
}

void JobTableModel::tickElapsed() {
  for (int row = 0; row < rowCount(); ++row) {
    if (jobAt(row).state == JobState::kRunning) {
      emit dataChanged(index(row, kElapsed), index(row, kElapsed), {Qt::DisplayRole});
    }
  }
}

void JobTableModel::retranslate() {
  emit headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
  if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
  emit summaryChanged();
}

}  // namespace fabricqa::ui
