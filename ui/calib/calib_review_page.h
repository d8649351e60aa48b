#pragma once
// Wizard pages 3 and 4. Review: the calibration is computed in the job queue (progress shown
// here and in the Jobs dock), then the per-view reprojection errors as a bar chart (click a view
// to drop it, or to take it back, and the calibration is recomputed), every parameter with its
// standard deviation, and the first pair rectified with horizontal lines beside the measured
// rectified vertical error. Save: writes the result as a new versioned record and activates it.
#include <QWizardPage>

class QBarSeries;
class QChart;
class QChartView;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace fabricqa::ui {

class CalibWizard;

class CalibReviewPage : public QWizardPage {
  Q_OBJECT

 public:
  explicit CalibReviewPage(CalibWizard& wizard);
  void initializePage() override;
  bool isComplete() const override;

  QTableWidget* parameters() const { return parameters_; }
  QLabel* summary() const { return summary_; }
  QLabel* verticalError() const { return vertical_error_; }
  QChartView* chart() const { return chart_view_; }
  int chartCategoryCount() const { return chart_categories_; }
  // What a click on view `index`'s bars does.
  void toggleView(int index);

 private:
  void onComputed();
  void showChart();
  void showParameters();

  CalibWizard& wizard_;
  QProgressBar* progress_;
  QLabel* status_;
  QChartView* chart_view_;
  QTableWidget* parameters_;
  QLabel* summary_;
  QLabel* rectified_;
  QLabel* vertical_error_;
  int chart_categories_ = 0;
};

class CalibSavePage : public QWizardPage {
  Q_OBJECT

 public:
  explicit CalibSavePage(CalibWizard& wizard);
  void initializePage() override;
  QPushButton* saveButton() const { return save_; }
  QLabel* status() const { return status_; }

 private:
  CalibWizard& wizard_;
  QLabel* description_;
  QPushButton* save_;
  QLabel* status_;
};

}  // namespace fabricqa::ui
