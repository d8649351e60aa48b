#pragma once
// Tools > Settings: the General page (language, lab, data folder, log level) and one page per
// OptionSet (today the job queue's; engine modules add theirs the same way). Everything is read
// from and written to the QSettings it is given; OK validates before anything is saved.
#include <QDialog>

#include "core/common/option_set.h"
#include "core/jobs/job_queue.h"
#include "ui/settings/general_settings.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSettings;
class QTabWidget;

namespace fabricqa::ui {

class OptionForm;

class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit SettingsDialog(QSettings& settings, QWidget* parent = nullptr);

  GeneralSettings general() const;  // what the General page shows

 public slots:
  void accept() override;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  QWidget* createGeneralPage();
  QWidget* createJobsPage();
  void restoreDefaults();
  void retranslateUi();

  QSettings& settings_;
  JobQueueOptions job_options_;
  OptionSet job_set_{"jobs"};

  QTabWidget* tabs_;
  QLabel* language_label_;
  QComboBox* language_combo_;
  QLabel* lab_label_;
  QLineEdit* lab_edit_;
  QLabel* folder_label_;
  QLineEdit* folder_edit_;
  QPushButton* browse_button_;
  QLabel* log_label_;
  QComboBox* log_combo_;
  QLabel* jobs_note_;
  OptionForm* job_form_;
  QPushButton* defaults_button_;
  QPushButton* ok_button_;
  QPushButton* cancel_button_;
};

}  // namespace fabricqa::ui
