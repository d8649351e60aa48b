#pragma once
// The cross-section plot beside the 3D view: height along the drawn line, with the wrinkle
// amplitude (max - min) measured on it.
#include <QChartView>

#include "ui/viewer/surface_probe.h"

namespace fabricqa::ui {

class ProfileChart : public QChartView {
  Q_OBJECT

 public:
  explicit ProfileChart(QWidget* parent = nullptr);

  void setProfile(const HeightProfile& profile);
  void clearProfile();
  const HeightProfile& profile() const { return profile_; }

 private:
  HeightProfile profile_;
};

}  // namespace fabricqa::ui
