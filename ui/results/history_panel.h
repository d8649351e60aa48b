#pragma once
// The engineer's history browser: the stored results filtered by date range, lot, specimen, method
// and a range of one scale's grade (smoothness, pilling or fuzzing), newest first; opening a row
// shows it in the results panel.
#include <QWidget>

#include <vector>

#include "core/store/records.h"

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace fabricqa::ui {

class HistoryPanel : public QWidget {
  Q_OBJECT

 public:
  explicit HistoryPanel(QWidget* parent = nullptr);

  void setDatabase(const QString& db_path);
  QString database() const { return db_path_; }
  ResultQuery query() const;
  // Runs the query; false (and the reason in the panel) when the database cannot be read.
  bool refresh();
  const std::vector<ResultRow>& rows() const { return rows_; }
  QTableWidget* table() const { return table_; }
  void openRow(int index);
  // The selected row, or -1.
  int selectedRow() const;
  // Asks for a re-grade of row `index`'s capture with the current model (the old result stays).
  void regradeRow(int index);
  // Asks for the repeatability study of row `index` (if it is a repetition of one).
  void openStudyOfRow(int index);
  void setStatus(const QString& text);
  // The manager's export of the current filters, as the Export button and File > Export ask it.
  void requestExport();

 signals:
  void rowOpened(const fabricqa::ResultRow& row, const QString& db_path);
  void regradeRequested(qint64 capture_id, const QString& specimen_code);
  void studyRequested(const QString& study, const QString& db_path);
  // The manager's export of the current filters (date range, lot, method).
  void exportRequested(const fabricqa::ResultQuery& query);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  // Fills the grade range boxes with the grades of the chosen scale (worst .. best).
  void fillGradeRange();

  QString db_path_;
  std::vector<ResultRow> rows_;
  QCheckBox* from_check_;
  QDateEdit* from_date_;
  QCheckBox* to_check_;
  QDateEdit* to_date_;
  QLabel* lot_label_;
  QLineEdit* lot_edit_;
  QLabel* specimen_label_;
  QLineEdit* specimen_edit_;
  QLabel* method_label_;
  QComboBox* method_combo_;
  QLabel* grade_label_;
  QComboBox* grade_scale_combo_;
  QComboBox* grade_min_combo_;
  QLabel* grade_to_label_;
  QComboBox* grade_max_combo_;
  QPushButton* search_button_;
  QPushButton* regrade_button_;
  QPushButton* study_button_;
  QPushButton* export_button_;
  QLabel* status_;
  QTableWidget* table_;
};

}  // namespace fabricqa::ui
