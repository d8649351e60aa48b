#pragma once
// A repeatability study's result: the spread of every grade and feature over the repetitions (the
// repeatability part of a gauge R&R table) with PDF and CSV exports.
#include <QDialog>

#include <vector>

#include "core/report/repeatability.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace fabricqa::ui {

class RepeatabilityDialog : public QDialog {
  Q_OBJECT

 public:
  RepeatabilityDialog(QString db_path, QString study, ReportOptions report, QWidget* parent = nullptr);

  // Reads the study's repetitions; false (and why in the dialog) when there are fewer than 2.
  bool load();
  const RepeatabilityStudy& study() const { return study_; }
  QTableWidget* table() const { return table_; }
  QString statusText() const;
  bool exportPdf(const QString& path, QString* problem = nullptr);
  bool exportCsv(const QString& path, QString* problem = nullptr);

 private:
  void ask(bool pdf);

  QString db_path_, study_id_;
  ReportOptions report_;
  std::vector<ResultRow> rows_;
  RepeatabilityStudy study_;
  QLabel* status_;
  QTableWidget* table_;
  QPushButton* pdf_button_;
  QPushButton* csv_button_;
};

}  // namespace fabricqa::ui
