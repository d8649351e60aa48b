#pragma once
// One graded specimen as the operator reads it: the grades large with their standard's name
// (AATCC TM124 SA grade and its continuous score, the pilling grade under its standard), the
// images (photo, wrinkle map, pill map, range map), the histograms, the features table, the
// operator's override of a grade (with a required reason, kept in the audit log) and the PDF and
// CSV exports made from the stored row. What result.json warns about the grades (a height map
// too coarse for the fabric) is shown above them. A failed capture or grading shows its error here too.
#include <QWidget>

#include <optional>
#include <string>

#include "core/common/json.h"
#include "core/report/pdf_report.h"
#include "core/store/records.h"

class QLabel;
class QPushButton;
class QTabWidget;
class QTableWidget;
class QVBoxLayout;

namespace fabricqa::ui {

class ResultPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ResultPanel(QWidget* parent = nullptr);

  // Loads the newest result of `code` from the database. False (and a message) if absent.
  bool showSpecimen(const QString& db_path, const QString& code);
  void showRow(const ResultRow& row, const QString& db_path);
  void showFailure(const QString& code, const QString& message);
  void setReportOptions(const ReportOptions& options) { report_ = options; }
  const ReportOptions& reportOptions() const { return report_; }
  void setOperatorName(const QString& name) { operator_name_ = name; }

  const std::optional<ResultRow>& row() const { return row_; }
  // The grade texts as shown ("SA-3.5", "4"), by standard; empty when not shown.
  QString gradeText(const QString& standard) const;
  QString message() const;
  // The triplicate test's line ("Test T-1 (3 of 3): ..."), empty when the specimen is in no test.
  QString testGradeText() const;

  // Override `standard`'s grade; false when refused (the reason is what the store requires).
  bool overrideGrade(const QString& standard, double value, const QString& who, const QString& reason,
                     QString* problem = nullptr);
  bool exportPdf(const QString& path, QString* problem = nullptr);
  bool exportCsv(const QString& path, QString* problem = nullptr);
  // The reconstruction's height map (height.pfm next to the result), empty if it is gone.
  QString heightMapPath() const;
  // "Open in 3D": a window with the 3D viewer on the height map; null when the viewer is not
  // built into this program or the map cannot be read (the user was told why).
  QWidget* open3d();

 signals:
  void rowChanged();
  void gradeOverridden();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuild();
  void askOverride(const QString& standard);
  void askExport(bool pdf);
  void retranslateUi();

  void loadTest();

  std::optional<ResultRow> row_;
  std::vector<ResultRow> test_rows_;  // the newest result of every specimen of row_'s test
  Json result_;
  QString db_path_;
  ReportOptions report_;
  QString operator_name_;

  QLabel* title_;
  QLabel* details_;
  QLabel* message_;
  QLabel* test_grade_;
  QWidget* grades_;
  QVBoxLayout* grades_layout_;
  QTabWidget* tabs_;
  QTableWidget* features_;
  QPushButton* pdf_button_;
  QPushButton* csv_button_;
  QPushButton* view3d_button_ = nullptr;  // only when the 3D viewer is linked
  std::map<QString, QLabel*> grade_labels_;
};

// "SA-3.5" for AATCC TM124, the plain number for the pilling scales, "F3" for fuzzing.
QString FormatGrade(const std::string& standard, double value);

}  // namespace fabricqa::ui
