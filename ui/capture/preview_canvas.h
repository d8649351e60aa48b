#pragma once
// The picture of one camera's live view with its overlays: the frame scaled to fit, the focus
// peaking tint over it, the grid, the loupe (in the corner away from the point it magnifies)
// and -- when the camera is gone or cannot be opened -- a banner with the
// reason and what to do. Everything it paints was computed elsewhere; it only draws.
#include <QImage>
#include <QString>
#include <QWidget>

#include "ui/capture/preview_overlays.h"

namespace fabricqa::ui {

class PreviewCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit PreviewCanvas(QWidget* parent = nullptr);

  // One frame and its overlays (peaking and loupe may be null).
  void setFrame(QImage image, QImage peaking, QImage loupe, QRect loupe_source);
  void clearFrame();
  void setGrid(PreviewGrid grid);
  void setLoupeEnabled(bool on);
  // Empty text removes the banner.
  void setStateBanner(const QString& text);
  void setPlaceholder(const QString& text);

  QString stateBanner() const { return banner_; }
  // Where the frame is drawn, in widget coordinates.
  QRectF imageRect() const;

 signals:
  // The operator clicked or hovered a point of the frame (0..1 on each axis).
  void loupePointChosen(QPointF point);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  void choosePoint(QPointF widget_pos);

  QImage image_, peaking_, loupe_;
  QRect loupe_source_;
  PreviewGrid grid_ = PreviewGrid::kOff;
  bool loupe_enabled_ = false;
  QString banner_;
  QString placeholder_;
};

}  // namespace fabricqa::ui
