#include "ui/capture/preview_canvas.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace fabricqa::ui {

PreviewCanvas::PreviewCanvas(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("previewCanvas"));
  setMinimumSize(320, 214);
  setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void PreviewCanvas::setFrame(QImage image, QImage peaking, QImage loupe, QRect loupe_source) {
  image_ = std::move(image);
  peaking_ = std::move(peaking);
  loupe_ = std::move(loupe);
  loupe_source_ = loupe_source;
  update();
}

void PreviewCanvas::clearFrame() {
  image_ = peaking_ = loupe_ = QImage();
  update();
}

void PreviewCanvas::setGrid(PreviewGrid grid) {
  grid_ = grid;
  update();
}

void PreviewCanvas::setLoupeEnabled(bool on) {
  loupe_enabled_ = on;
  setMouseTracking(on);
  setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
  update();
}

void PreviewCanvas::setStateBanner(const QString& text) {
  if (text == banner_) return;
  banner_ = text;
  update();
}

void PreviewCanvas::setPlaceholder(const QString& text) {
  placeholder_ = text;
  update();
}

QRectF PreviewCanvas::imageRect() const {
  if (image_.isNull()) return {};
  const QSizeF fitted = QSizeF(image_.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
  return QRectF(QPointF((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted);
}

void PreviewCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(32, 32, 32));
  const QRectF target = imageRect();
  if (!image_.isNull()) {
    p.drawImage(target, image_);
    if (!peaking_.isNull()) p.drawImage(target, peaking_);
    if (grid_ != PreviewGrid::kOff) {
      const int divisions = grid_ == PreviewGrid::kThirds ? 3 : 8;
      p.setPen(QPen(QColor(255, 255, 255, grid_ == PreviewGrid::kThirds ? 170 : 110), 1));
      for (int i = 1; i < divisions; ++i) {
        const double x = target.left() + target.width() * i / divisions;
        const double y = target.top() + target.height() * i / divisions;
        p.drawLine(QPointF(x, target.top()), QPointF(x, target.bottom()));
        p.drawLine(QPointF(target.left(), y), QPointF(target.right(), y));
      }
    }
    if (loupe_enabled_ && !loupe_.isNull()) {
      // Where the loupe looks, as a frame on the picture.
      const double sx = target.width() / image_.width(), sy = target.height() / image_.height();
      const QRectF marked(target.left() + loupe_source_.x() * sx, target.top() + loupe_source_.y() * sy,
                          loupe_source_.width() * sx, loupe_source_.height() * sy);
      p.setPen(QPen(QColor(255, 220, 0), 1));
      p.drawRect(marked);
      // The loupe sits in the corner away from the point it shows, so it never hides it.
      const QSize size = loupe_.size().boundedTo(QSize(width() / 2, height() / 2));
      const bool right = marked.center().x() < target.center().x();
      const bool bottom = marked.center().y() < target.center().y();
      const QRect box(right ? width() - size.width() - 4 : 4, bottom ? height() - size.height() - 4 : 4,
                      size.width(), size.height());
      p.drawImage(box.topLeft(), loupe_, QRect(QPoint(0, 0), size));
      p.setPen(QPen(QColor(255, 220, 0), 2));
      p.drawRect(box.adjusted(-1, -1, 0, 0));
    }
  } else if (!placeholder_.isEmpty() && banner_.isEmpty()) {
    p.setPen(QColor(190, 190, 190));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
  }
  if (!banner_.isEmpty()) {
    // Over the last frame (dimmed): the operator sees which camera is gone and what to do.
    p.fillRect(rect(), QColor(0, 0, 0, image_.isNull() ? 255 : 170));
    QFont f = font();
    f.setBold(true);
    p.setFont(f);
    p.setPen(QColor(255, 120, 100));
    p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, banner_);
  }
}

void PreviewCanvas::choosePoint(QPointF widget_pos) {
  const QRectF target = imageRect();
  if (target.isEmpty() || !target.contains(widget_pos)) return;
  emit loupePointChosen(QPointF((widget_pos.x() - target.left()) / target.width(),
                                (widget_pos.y() - target.top()) / target.height()));
}

void PreviewCanvas::mousePressEvent(QMouseEvent* event) {
  if (loupe_enabled_ && event->button() == Qt::LeftButton) choosePoint(event->position());
  QWidget::mousePressEvent(event);
}

void PreviewCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (loupe_enabled_) choosePoint(event->position());
  QWidget::mouseMoveEvent(event);
}

}  // namespace fabricqa::ui
