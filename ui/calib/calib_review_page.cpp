#include "ui/calib/calib_review_page.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QHeaderView>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <cmath>

#include "core/calib/calibration_store.h"
#include "core/common/error.h"
#include "ui/calib/calib_wizard.h"

namespace fabricqa::ui {
namespace {

QString ValueWithSigma(double value, const MonoCalibration& mono, const std::string& name, int decimals) {
  for (const auto& [n, sigma] : mono.std_dev) {
    if (n == name && sigma >= 0 && std::isfinite(sigma))
      return QStringLiteral("%1 \u00b1 %2").arg(value, 0, 'f', decimals).arg(sigma, 0, 'g', 2);
  }
  return QString::number(value, 'f', decimals);
}

double ViewRms(const MonoCalibration& mono, const std::string& name) {
  for (const CalibrationView& v : mono.views)
    if (v.name == name) return v.used ? v.rms_px : 0;
  return 0;
}

}  // namespace

CalibReviewPage::CalibReviewPage(CalibWizard& wizard) : wizard_(wizard) {
  setObjectName(QStringLiteral("calibReviewPage"));
  setTitle(tr("Compute and review"));
  setSubTitle(tr("Click a view's bars to leave it out (or take it back); the calibration is computed again."));
  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  status_ = new QLabel;
  status_->setObjectName(QStringLiteral("calibComputeStatus"));
  status_->setWordWrap(true);
  auto* chart = new QChart;
  chart->setTitle(tr("Reprojection error per view (px)"));
  chart_view_ = new QChartView(chart);
  chart_view_->setMinimumHeight(220);
  parameters_ = new QTableWidget(0, 3);
  parameters_->setObjectName(QStringLiteral("calibParameters"));
  parameters_->setHorizontalHeaderLabels({tr("Parameter"), tr("Left camera"), tr("Right camera")});
  parameters_->horizontalHeader()->setStretchLastSection(true);
  parameters_->verticalHeader()->hide();
  parameters_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  summary_ = new QLabel;
  summary_->setObjectName(QStringLiteral("calibSummary"));
  summary_->setWordWrap(true);
  rectified_ = new QLabel;
  rectified_->setMinimumHeight(160);
  rectified_->setAlignment(Qt::AlignCenter);
  vertical_error_ = new QLabel;
  vertical_error_->setObjectName(QStringLiteral("calibVerticalError"));
  auto* right = new QVBoxLayout;
  right->addWidget(parameters_, 1);
  right->addWidget(summary_);
  auto* top = new QHBoxLayout;
  top->addWidget(chart_view_, 1);
  top->addLayout(right, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addLayout(top, 2);
  layout->addWidget(rectified_, 1);
  layout->addWidget(vertical_error_);

  connect(&wizard_, &CalibWizard::computeProgress, this, [this](double f, const QString& stage) {
    progress_->setValue(static_cast<int>(std::lround(100 * f)));
    status_->setText(tr("Computing: %1").arg(stage));
  });
  connect(&wizard_, &CalibWizard::computed, this, &CalibReviewPage::onComputed);
  connect(&wizard_, &CalibWizard::computeFailed, this, [this](const QString& message) {
    progress_->setValue(0);
    status_->setText(tr("The calibration failed: %1").arg(message));
    showChart();
    emit completeChanged();
  });
}

void CalibReviewPage::initializePage() {
  progress_->setValue(0);
  status_->setText(tr("Computing..."));
  wizard_.compute();
  emit completeChanged();
}

bool CalibReviewPage::isComplete() const { return wizard_.result().has_value() && !wizard_.computing(); }

void CalibReviewPage::toggleView(int index) {
  if (index < 0 || index >= static_cast<int>(wizard_.views().size())) return;
  status_->setText(tr("Computing again..."));
  wizard_.setViewDropped(index, !wizard_.views()[index].dropped);
  emit completeChanged();
}

void CalibReviewPage::onComputed() {
  progress_->setValue(100);
  const StereoCalibrationResult& r = *wizard_.result();
  status_->setText(tr("Calibrated from %n view(s).", nullptr, static_cast<int>(r.report.pair_names.size())));
  showChart();
  showParameters();
  const QImage& preview = wizard_.rectifiedPreview();
  rectified_->setPixmap(preview.isNull() ? QPixmap()
                                         : QPixmap::fromImage(preview).scaled(rectified_->width(), 300, Qt::KeepAspectRatio,
                                                                              Qt::SmoothTransformation));
  vertical_error_->setText(tr("Rectified vertical error of the matched target points: %1 px RMS, %2 px max "
                              "(the lines must run through the same features in both images).")
                               .arg(r.report.vertical_error_rms_px, 0, 'f', 3)
                               .arg(r.report.vertical_error_max_px, 0, 'f', 3));
  emit completeChanged();
}

void CalibReviewPage::showChart() {
  QChart* chart = chart_view_->chart();
  chart->removeAllSeries();
  for (QAbstractAxis* axis : chart->axes()) {
    chart->removeAxis(axis);
    delete axis;
  }
  auto* left = new QBarSet(tr("left"));
  auto* right = new QBarSet(tr("right"));
  QStringList categories;
  const auto& result = wizard_.result();
  double top = 0.1;
  for (const CalibView& v : wizard_.views()) {
    const double l = result && !v.dropped ? ViewRms(result->left, v.name) : 0;
    const double r = result && !v.dropped ? ViewRms(result->right, v.name) : 0;
    *left << l;
    *right << r;
    top = std::max({top, l, r});
    categories << (v.dropped ? tr("%1 (dropped)").arg(QString::fromStdString(v.name)) : QString::fromStdString(v.name));
  }
  auto* series = new QBarSeries;
  series->append(left);
  series->append(right);
  chart->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(categories);
  auto* y = new QValueAxis;
  y->setRange(0, top * 1.15);
  y->setTitleText(tr("px"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  chart_categories_ = static_cast<int>(categories.size());
  connect(series, &QBarSeries::clicked, this, [this](int index, QBarSet*) { toggleView(index); });
}

void CalibReviewPage::showParameters() {
  const StereoCalibrationResult& r = *wizard_.result();
  const MonoCalibration* cams[2] = {&r.left, &r.right};
  struct Row {
    QString label;
    std::string name;
    int decimals;
  };
  const Row rows[] = {{tr("fx (px)"), "fx", 2}, {tr("fy (px)"), "fy", 2}, {tr("cx (px)"), "cx", 2},
                      {tr("cy (px)"), "cy", 2}, {tr("k1"), "k1", 5},      {tr("k2"), "k2", 5},
                      {tr("p1"), "p1", 6},      {tr("p2"), "p2", 6},      {tr("k3"), "k3", 5}};
  parameters_->setRowCount(0);
  auto add = [&](const QString& label, const QString& a, const QString& b) {
    const int row = parameters_->rowCount();
    parameters_->insertRow(row);
    parameters_->setItem(row, 0, new QTableWidgetItem(label));
    parameters_->setItem(row, 1, new QTableWidgetItem(a));
    parameters_->setItem(row, 2, new QTableWidgetItem(b));
  };
  for (const Row& row : rows) {
    QString cells[2];
    for (int c = 0; c < 2; ++c) {
      const MonoCalibration& m = *cams[c];
      const double values[9] = {m.K(0, 0), m.K(1, 1), m.K(0, 2), m.K(1, 2), m.D(0), m.D(1), m.D(2), m.D(3), m.D(4)};
      cells[c] = ValueWithSigma(values[&row - rows], m, row.name, row.decimals);
    }
    add(row.label, cells[0], cells[1]);
  }
  add(tr("RMS (px)"), QString::number(r.report.rms_left_px, 'f', 3), QString::number(r.report.rms_right_px, 'f', 3));
  add(tr("coverage"), QString::number(100 * r.report.coverage_fraction_left, 'f', 0) + QStringLiteral(" %"),
      QString::number(100 * r.report.coverage_fraction_right, 'f', 0) + QStringLiteral(" %"));
  parameters_->resizeColumnsToContents();
  QString text = tr("Stereo RMS %1 px, baseline %2 mm, model %3.")
                     .arg(r.report.rms_stereo_px, 0, 'f', 3)
                     .arg(r.report.baseline_mm, 0, 'f', 2)
                     .arg(QString::fromStdString(r.calibration.meta.model));
  if (r.report.cameras_swapped) text += QLatin1Char(' ') + QString::fromStdString(r.report.swap_message);
  summary_->setText(text);
}

// ---------------------------------------------------------------------------------------------
CalibSavePage::CalibSavePage(CalibWizard& wizard) : wizard_(wizard) {
  setObjectName(QStringLiteral("calibSavePage"));
  setTitle(tr("Save and activate"));
  description_ = new QLabel;
  description_->setWordWrap(true);
  save_ = new QPushButton(tr("Save and activate"));
  save_->setObjectName(QStringLiteral("saveCalibration"));
  status_ = new QLabel;
  status_->setObjectName(QStringLiteral("calibSaveStatus"));
  status_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(description_);
  layout->addWidget(save_, 0, Qt::AlignLeft);
  layout->addWidget(status_);
  layout->addStretch();
  connect(save_, &QPushButton::clicked, this, [this] {
    try {
      const QString path = wizard_.saveAndActivate();
      status_->setText(tr("Saved as %1 and made the active calibration.").arg(path));
      save_->setEnabled(false);
    } catch (const std::exception& e) {
      status_->setText(tr("Not saved: %1. The calibration that was active stays active.").arg(QString::fromUtf8(e.what())));
    }
  });
}

void CalibSavePage::initializePage() {
  const std::string active = ActiveCalibrationId(wizard_.calibrationsDir());
  const QString id = wizard_.result() ? QString::fromStdString(wizard_.result()->calibration.meta.id) : QString();
  description_->setText(
      tr("The new calibration %1 is kept as a new version in %2. The active calibration now is %3; it stays active "
         "unless the new one is saved and reads back.")
          .arg(id, QString::fromStdString(wizard_.calibrationsDir()),
               active.empty() ? tr("(none)") : QString::fromStdString(active)));
  save_->setEnabled(wizard_.result().has_value());
  status_->clear();
}

}  // namespace fabricqa::ui
