#pragma once
// A Cancel push button in each unfinished job's row. Painted, not a real widget per row, so a
// long job history costs no widgets; clicks arrive through editorEvent.
#include <QPersistentModelIndex>
#include <QStyledItemDelegate>

#include "core/jobs/job.h"

namespace fabricqa::ui {

class JobCancelDelegate : public QStyledItemDelegate {
  Q_OBJECT

 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  void paint(QPainter* painter, const QStyleOptionViewItem& option,
             const QModelIndex& index) const override;
  QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;
  bool editorEvent(QEvent* event, QAbstractItemModel* model, const QStyleOptionViewItem& option,
                   const QModelIndex& index) override;

  // The button's rectangle inside a cell (tests click its centre).
  static QRect buttonRect(const QRect& cell);

 signals:
  void cancelRequested(fabricqa::JobId id);

 private:
  QPersistentModelIndex pressed_;
};

}  // namespace fabricqa::ui
