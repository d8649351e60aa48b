#include "ui/settings/settings_dialog.h"

#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTabWidget>
#include <QVBoxLayout>

#include "core/common/error.h"
#include "ui/i18n/language_manager.h"
#include "ui/settings/job_queue_settings.h"
#include "ui/settings/option_settings.h"
#include "ui/widgets/option_form.h"

namespace fabricqa::ui {

SettingsDialog::SettingsDialog(QSettings& settings, QWidget* parent)
    : QDialog(parent), settings_(settings) {
  setObjectName(QStringLiteral("settingsDialog"));
  DescribeJobQueueOptions(job_options_, job_set_);
  LoadOptionSet(settings_, job_set_);

  auto* layout = new QVBoxLayout(this);
  tabs_ = new QTabWidget(this);
  tabs_->addTab(createGeneralPage(), QString());
  tabs_->addTab(createJobsPage(), QString());
  layout->addWidget(tabs_);

  auto* buttons = new QHBoxLayout;
  defaults_button_ = new QPushButton(this);
  ok_button_ = new QPushButton(this);
  ok_button_->setDefault(true);
  cancel_button_ = new QPushButton(this);
  buttons->addWidget(defaults_button_);
  buttons->addStretch();
  buttons->addWidget(ok_button_);
  buttons->addWidget(cancel_button_);
  layout->addLayout(buttons);
  connect(defaults_button_, &QPushButton::clicked, this, &SettingsDialog::restoreDefaults);
  connect(ok_button_, &QPushButton::clicked, this, &SettingsDialog::accept);
  connect(cancel_button_, &QPushButton::clicked, this, &SettingsDialog::reject);

  const GeneralSettings current = GeneralSettings::Load(settings_);
  for (const auto& choice : LanguageManager::available()) {
    language_combo_->addItem(choice.native_name, choice.code);
  }
  language_combo_->setCurrentIndex(language_combo_->findData(current.language));
  lab_edit_->setText(current.lab_name);
  folder_edit_->setText(current.data_folder);
  log_combo_->addItems({QString(), QString(), QString(), QString()});
  log_combo_->setCurrentIndex(static_cast<int>(current.log_level));
  retranslateUi();
  resize(560, 360);
}

QWidget* SettingsDialog::createGeneralPage() {
  auto* page = new QWidget(this);
  auto* form = new QFormLayout(page);
  language_label_ = new QLabel(page);
  language_combo_ = new QComboBox(page);
  language_combo_->setObjectName(QStringLiteral("languageCombo"));
  language_label_->setBuddy(language_combo_);
  form->addRow(language_label_, language_combo_);

  lab_label_ = new QLabel(page);
  lab_edit_ = new QLineEdit(page);
  lab_edit_->setObjectName(QStringLiteral("labNameEdit"));
  lab_label_->setBuddy(lab_edit_);
  form->addRow(lab_label_, lab_edit_);

  folder_label_ = new QLabel(page);
  folder_edit_ = new QLineEdit(page);
  folder_edit_->setObjectName(QStringLiteral("dataFolderEdit"));
  browse_button_ = new QPushButton(page);
  auto* folder_row = new QHBoxLayout;
  folder_row->addWidget(folder_edit_);
  folder_row->addWidget(browse_button_);
  folder_label_->setBuddy(folder_edit_);
  form->addRow(folder_label_, folder_row);
  connect(browse_button_, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Data folder"), folder_edit_->text());
    if (!dir.isEmpty()) folder_edit_->setText(dir);
  });

  log_label_ = new QLabel(page);
  log_combo_ = new QComboBox(page);
  log_combo_->setObjectName(QStringLiteral("logLevelCombo"));
  log_label_->setBuddy(log_combo_);
  form->addRow(log_label_, log_combo_);
  return page;
}

QWidget* SettingsDialog::createJobsPage() {
  auto* page = new QWidget(this);
  auto* layout = new QVBoxLayout(page);
  job_form_ = new OptionForm(job_set_, page);
  job_form_->setObjectName(QStringLiteral("jobOptionForm"));
  layout->addWidget(job_form_);
  jobs_note_ = new QLabel(page);
  jobs_note_->setWordWrap(true);
  layout->addWidget(jobs_note_);
  layout->addStretch();
  return page;
}

GeneralSettings SettingsDialog::general() const {
  GeneralSettings g;
  g.language = language_combo_->currentData().toString();
  g.lab_name = lab_edit_->text().trimmed();
  g.data_folder = folder_edit_->text().trimmed();
  if (g.data_folder.isEmpty()) g.data_folder = GeneralSettings::DefaultDataFolder();
  g.log_level = static_cast<LogLevel>(std::max(0, log_combo_->currentIndex()));
  return g;
}

void SettingsDialog::restoreDefaults() {
  if (tabs_->currentIndex() == 1) {
    job_form_->resetToDefaults();
    return;
  }
  language_combo_->setCurrentIndex(language_combo_->findData(GeneralSettings::DefaultLanguage()));
  lab_edit_->clear();
  folder_edit_->setText(GeneralSettings::DefaultDataFolder());
  log_combo_->setCurrentIndex(static_cast<int>(LogLevel::kInfo));
}

void SettingsDialog::accept() {
  try {
    job_form_->apply();
    job_options_.Check();
  } catch (const Error& e) {
    tabs_->setCurrentIndex(1);
    QMessageBox::warning(this, windowTitle(), QString::fromStdString(e.what()));
    return;
  }
  general().Save(settings_);
  SaveOptionSet(settings_, job_set_);
  settings_.sync();
  QDialog::accept();
}

void SettingsDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDialog::changeEvent(event);
}

void SettingsDialog::retranslateUi() {
  setWindowTitle(tr("Settings"));
  tabs_->setTabText(0, tr("General"));
  tabs_->setTabText(1, tr("Jobs"));
  language_label_->setText(tr("&Language:"));
  lab_label_->setText(tr("La&b name:"));
  lab_edit_->setPlaceholderText(tr("shown in the title bar"));
  folder_label_->setText(tr("&Data folder:"));
  browse_button_->setText(tr("Browse..."));
  log_label_->setText(tr("Log le&vel:"));
  log_combo_->setItemText(0, tr("Debug"));
  log_combo_->setItemText(1, tr("Info"));
  log_combo_->setItemText(2, tr("Warning"));
  log_combo_->setItemText(3, tr("Error"));
  jobs_note_->setText(tr("Changes to the job queue take effect the next time FabricQA starts."));
  defaults_button_->setText(tr("Restore &Defaults"));
  ok_button_->setText(tr("OK"));
  cancel_button_->setText(tr("Cancel"));
}

}  // namespace fabricqa::ui
