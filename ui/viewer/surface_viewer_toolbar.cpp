// SurfaceViewer's tool bar and the state of its controls.
#include <algorithm>
#include <cmath>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QSlider>
#include <QToolBar>
#include <QToolButton>

#include "ui/viewer/surface_viewer.h"

namespace fabricqa::ui {

namespace {

// Slider position 0..100 <-> exaggeration 1..100 on a log scale: flat fabrics need x20..x50.
double ExaggerationForSlider(int position) { return std::pow(10.0, position / 50.0); }
int SliderForExaggeration(double factor) {
  return std::clamp(static_cast<int>(std::lround(50.0 * std::log10(std::max(factor, 1.0)))), 0, 100);
}

}  // namespace

void SurfaceViewer::buildToolBar() {
  tool_bar_ = new QToolBar(tr("3D view"), this);
  tool_bar_->setIconSize(QSize(16, 16));
  tool_bar_->addAction(tr("Top"), this, [this] { applyPreset(CameraPreset::kTop); });
  tool_bar_->addAction(tr("Oblique"), this, [this] { applyPreset(CameraPreset::kOblique); });
  tool_bar_->addAction(tr("Side"), this, [this] { applyPreset(CameraPreset::kSide); });
  tool_bar_->addAction(tr("Reset"), this, [this] { resetView(); });
  link_action_ = tool_bar_->addAction(tr("Link views"));
  link_action_->setCheckable(true);
  link_action_->setToolTip(tr("The views of every 3D window with this on turn together (compare specimens)"));
  connect(link_action_, &QAction::toggled, this, [this](bool on) { setLinkedWithOthers(on); });
  orthographic_action_ = tool_bar_->addAction(tr("Orthographic"));
  orthographic_action_->setCheckable(true);
  connect(orthographic_action_, &QAction::toggled, this, [this](bool on) { setOrthographic(on); });
  tool_bar_->addSeparator();

  tool_bar_->addWidget(new QLabel(tr("Height x"), tool_bar_));
  exaggeration_slider_ = new QSlider(Qt::Horizontal, tool_bar_);
  exaggeration_slider_->setRange(0, 100);
  exaggeration_slider_->setFixedWidth(110);
  exaggeration_slider_->setToolTip(tr("Vertical exaggeration (1x to 100x)"));
  tool_bar_->addWidget(exaggeration_slider_);
  exaggeration_label_ = new QLabel(tool_bar_);
  exaggeration_label_->setMinimumWidth(40);
  tool_bar_->addWidget(exaggeration_label_);
  connect(exaggeration_slider_, &QSlider::valueChanged, this, [this](int position) {
    if (!updating_controls_) {
      setExaggeration(ExaggerationForSlider(position));
    }
  });
  tool_bar_->addSeparator();

  coloring_ = new QComboBox(tool_bar_);
  coloring_->addItem(tr("Colour by height"));
  coloring_->addItem(tr("Photo texture"));
  tool_bar_->addWidget(coloring_);
  connect(coloring_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (!updating_controls_) {
      setTextured(index == 1);
    }
  });
  range_min_ = new QDoubleSpinBox(tool_bar_);
  range_max_ = new QDoubleSpinBox(tool_bar_);
  for (QDoubleSpinBox* box : {range_min_, range_max_}) {
    box->setRange(-1000.0, 1000.0);
    box->setDecimals(2);
    box->setSingleStep(0.05);
    box->setSuffix(tr(" mm"));
    box->setToolTip(tr("Colour range"));
    tool_bar_->addWidget(box);
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
      if (!updating_controls_) {
        setColorRange(range_min_->value(), range_max_->value());
      }
    });
  }
  tool_bar_->addAction(tr("Auto range"), this, [this] { autoColorRange(); });
  tool_bar_->addSeparator();

  auto* overlays = new QToolButton(tool_bar_);
  overlays->setText(tr("Show"));
  overlays->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(overlays);
  const std::pair<OverlayKind, QString> kinds[] = {
      {OverlayKind::kRidges, tr("Wrinkle ridges")},   {OverlayKind::kValleys, tr("Wrinkle valleys")},
      {OverlayKind::kPills, tr("Pills")},             {OverlayKind::kReferencePlane, tr("Reference plane")},
      {OverlayKind::kLeveling, tr("Leveling surface")}, {OverlayKind::kBoundary, tr("Specimen boundary")}};
  for (const auto& [kind, label] : kinds) {
    QAction* action = menu->addAction(label);
    action->setCheckable(true);
    action->setChecked(scene_->overlayVisible(kind));
    connect(action, &QAction::toggled, this,
            [this, kind = kind](bool on) { setOverlayVisible(kind, on); });
  }
  menu->addSeparator();
  QAction* bar = menu->addAction(tr("Colour bar"));
  bar->setCheckable(true);
  bar->setChecked(true);
  connect(bar, &QAction::toggled, this, [this](bool on) { setColorBarVisible(on); });
  QAction* axes = menu->addAction(tr("Axes (mm)"));
  axes->setCheckable(true);
  axes->setChecked(true);
  connect(axes, &QAction::toggled, this, [this](bool on) { setAxesVisible(on); });
  overlays->setMenu(menu);
  tool_bar_->addWidget(overlays);

  section_action_ = tool_bar_->addAction(tr("Cross-section"));
  section_action_->setCheckable(true);
  section_action_->setToolTip(tr("Drag a line on the surface to plot its height profile"));
  connect(section_action_, &QAction::toggled, this, [this](bool on) { setCrossSectionMode(on); });
  tool_bar_->addSeparator();
  tool_bar_->addAction(tr("Screenshot..."), this, [this] { askScreenshot(); });
  tool_bar_->addAction(tr("Export surface..."), this, [this] { askExport(); });
}

void SurfaceViewer::syncControls() {
  updating_controls_ = true;
  exaggeration_slider_->setValue(SliderForExaggeration(scene_->exaggeration()));
  exaggeration_label_->setText(QStringLiteral("%1x").arg(scene_->exaggeration(), 0, 'f', 1));
  coloring_->setCurrentIndex(scene_->textured() ? 1 : 0);
  coloring_->setEnabled(scene_->hasTexture());
  range_min_->setValue(scene_->colorRange()[0]);
  range_max_->setValue(scene_->colorRange()[1]);
  range_min_->setEnabled(!scene_->textured());
  range_max_->setEnabled(!scene_->textured());
  orthographic_action_->setChecked(scene_->orthographic());
  section_action_->setChecked(cross_section_mode_);
  updating_controls_ = false;
}

}  // namespace fabricqa::ui
