#include "ui/viewer/profile_chart.h"

#include <cmath>

#include <QChart>
#include <QLineSeries>
#include <QValueAxis>

namespace fabricqa::ui {

ProfileChart::ProfileChart(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setMinimumWidth(260);
  clearProfile();
}

void ProfileChart::clearProfile() {
  profile_ = {};
  auto* chart = new QChart;
  chart->setTitle(tr("Cross-section: switch the tool on and drag a line on the surface"));
  chart->legend()->hide();
  setChart(chart);  // QChartView deletes the previous chart
}

void ProfileChart::setProfile(const HeightProfile& profile) {
  profile_ = profile;
  auto* chart = new QChart;
  chart->legend()->hide();
  auto* x_axis = new QValueAxis;
  x_axis->setTitleText(tr("distance along the line (mm)"));
  x_axis->setLabelFormat("%.1f");
  auto* y_axis = new QValueAxis;
  y_axis->setTitleText(tr("height (mm)"));
  y_axis->setLabelFormat("%.2f");
  chart->addAxis(x_axis, Qt::AlignBottom);
  chart->addAxis(y_axis, Qt::AlignLeft);

  // Unknown heights split the line: no segment is drawn across a hole.
  QLineSeries* series = nullptr;
  double lo = INFINITY, hi = -INFINITY;
  const QPen pen(QColor(40, 110, 200), 1.6);
  for (size_t i = 0; i < profile.distance_mm.size(); ++i) {
    const double h = profile.height_mm[i];
    if (!std::isfinite(h)) {
      series = nullptr;
      continue;
    }
    if (series == nullptr) {
      series = new QLineSeries;
      series->setPen(pen);
      chart->addSeries(series);
      series->attachAxis(x_axis);
      series->attachAxis(y_axis);
    }
    series->append(profile.distance_mm[i], h);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  const double length = profile.distance_mm.empty() ? 1.0 : profile.distance_mm.back();
  x_axis->setRange(0.0, std::max(length, 1e-3));
  if (profile.known_samples > 0) {
    const double pad = std::max(0.05 * (hi - lo), 1e-3);
    y_axis->setRange(lo - pad, hi + pad);
    chart->setTitle(tr("Wrinkle amplitude (max - min): %1 mm over %2 mm")
                        .arg(profile.amplitude_mm, 0, 'f', 3)
                        .arg(length, 0, 'f', 1));
  } else {
    chart->setTitle(tr("No known heights along this line"));
  }
  setChart(chart);
}

}  // namespace fabricqa::ui
