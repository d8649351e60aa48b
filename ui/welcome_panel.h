#pragma once
// The central area until the capture and results views exist: only facts about this
// installation — where data, log and settings live, which resources and engine libraries are in
// use, and what the job queue is doing.
#include <QWidget>

#include "ui/settings/general_settings.h"

class QLabel;
class QPushButton;

namespace fabricqa::ui {

class JobTableModel;

class WelcomePanel : public QWidget {
  Q_OBJECT

 public:
  WelcomePanel(JobTableModel* jobs, QString settings_file, QWidget* parent = nullptr);

  void setGeneralSettings(const GeneralSettings& general);
  QString jobsSummaryText() const;

 signals:
  void selfTestRequested();
  void openDataFolderRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void updateJobs();
  static QString pathLink(const QString& path);

  JobTableModel* jobs_;
  QString settings_file_;
  GeneralSettings general_;
  QString resources_;        // the folder, or why it was not found
  bool resources_ok_ = false;
  QString library_versions_;  // "Qt 6.4.2 · VTK 9.1.0 · OpenCV 4.6.0 · ..."

  QLabel* title_;
  QLabel* subtitle_;
  QLabel* labels_[6];
  QLabel* values_[6];
  QPushButton* self_test_button_;
  QPushButton* open_folder_button_;
};

}  // namespace fabricqa::ui
