#include "ui/jobs/job_cancel_delegate.h"

#include <QApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QStyleOptionButton>

#include "ui/jobs/job_table_model.h"

namespace fabricqa::ui {

QRect JobCancelDelegate::buttonRect(const QRect& cell) { return cell.adjusted(3, 2, -3, -2); }

void JobCancelDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option,
                              const QModelIndex& index) const {
  QStyleOptionViewItem background = option;
  initStyleOption(&background, index);
  background.text.clear();
  QStyle* style = option.widget ? option.widget->style() : QApplication::style();
  style->drawControl(QStyle::CE_ItemViewItem, &background, painter, option.widget);
  if (!index.data(JobTableModel::kCancellableRole).toBool()) return;

  QStyleOptionButton button;
  button.rect = buttonRect(option.rect);
  button.text = index.data(Qt::DisplayRole).toString();
  button.palette = option.palette;
  button.fontMetrics = option.fontMetrics;
  button.state = QStyle::State_Enabled | QStyle::State_Raised;
  if (pressed_.isValid() && pressed_ == index) button.state |= QStyle::State_Sunken;
  style->drawControl(QStyle::CE_PushButton, &button, painter, option.widget);
}

QSize JobCancelDelegate::sizeHint(const QStyleOptionViewItem& option,
                                  const QModelIndex& index) const {
  const QString text = index.data(Qt::DisplayRole).toString();
  return {option.fontMetrics.horizontalAdvance(text) + 28, option.fontMetrics.height() + 10};
}

bool JobCancelDelegate::editorEvent(QEvent* event, QAbstractItemModel* model,
                                    const QStyleOptionViewItem& option, const QModelIndex& index) {
  if (event->type() != QEvent::MouseButtonPress && event->type() != QEvent::MouseButtonRelease) {
    return QStyledItemDelegate::editorEvent(event, model, option, index);
  }
  auto* mouse = static_cast<QMouseEvent*>(event);
  const bool on_button = mouse->button() == Qt::LeftButton &&
                         buttonRect(option.rect).contains(mouse->position().toPoint()) &&
                         index.data(JobTableModel::kCancellableRole).toBool();
  if (event->type() == QEvent::MouseButtonPress) {
    pressed_ = on_button ? QPersistentModelIndex(index) : QPersistentModelIndex();
    return on_button;
  }
  const bool clicked = on_button && pressed_ == index;
  pressed_ = QPersistentModelIndex();
  if (clicked) {
    emit cancelRequested(index.data(JobTableModel::kJobIdRole).toULongLong());
  }
  return clicked;
}

}  // namespace fabricqa::ui
