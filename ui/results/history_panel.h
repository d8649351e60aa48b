#pragma once
// The engineer's history browser: the stored results filtered by date range, lot, specimen and
// method, newest first; opening a row shows it in the results panel.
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

 signals:
  void rowOpened(const fabricqa::ResultRow& row, const QString& db_path);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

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
  QPushButton* search_button_;
  QLabel* status_;
  QTableWidget* table_;
};

}  // namespace fabricqa::ui
