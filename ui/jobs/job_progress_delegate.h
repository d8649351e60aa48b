#pragma once
// Draws a job's overall progress as a native progress bar inside its table cell.
#include <QStyledItemDelegate>

namespace fabricqa::ui {

class JobProgressDelegate : public QStyledItemDelegate {
  Q_OBJECT

 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  void paint(QPainter* painter, const QStyleOptionViewItem& option,
             const QModelIndex& index) const override;
  QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;
};

}  // namespace fabricqa::ui
