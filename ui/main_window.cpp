#include "ui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDesktopServices>
#include <QDir>
#include <QLabel>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QUrl>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/store/results_store.h"
#include "ui/models/models_window.h"
#include "ui/about/about_dialog.h"
#include "core/camera/stereo_rig.h"
#include "ui/calib/calib_wizard.h"
#include "ui/capture/capture_panel.h"
#include "ui/capture/capture_session.h"
#include "ui/capture/live_preview.h"
#include "ui/i18n/language_manager.h"
#include "ui/jobs/job_event_bridge.h"
#include "ui/jobs/job_table_model.h"
#include "ui/jobs/jobs_dock.h"
#include "ui/jobs/self_test_job.h"
#include "ui/log/log_dock.h"
#include "ui/results/database_check.h"
#include "ui/results/history_panel.h"
#include "ui/results/result_panel.h"
#include "ui/results/workflow_links.h"
#include "ui/settings/settings_dialog.h"
#include "ui/welcome_panel.h"

namespace fabricqa::ui {
namespace {

// Toolbar buttons show the menu text without its mnemonic. Qt drops a bare '&' itself, but
// CJK menus mark mnemonics as a "(&X)" suffix, which would leave a stray "(X)" on the button.
QString ToolbarText(QString text) {
  static const QRegularExpression cjk_mnemonic(QStringLiteral("\\(&.\\)"));
  text.remove(cjk_mnemonic);
  text.remove(QLatin1Char('&'));
  text.remove(QStringLiteral("..."));
  text.remove(QChar(0x2026));  // ellipsis
  return text.trimmed();
}

}  // namespace

MainWindow::MainWindow(JobQueue& queue, QSettings& settings, LanguageManager& languages,
                       QWidget* parent)
    : QMainWindow(parent), queue_(queue), settings_(settings), languages_(languages) {
  setObjectName(QStringLiteral("mainWindow"));
  general_ = GeneralSettings::Load(settings_);
  // The caller already chose the language (saved setting or --language); keep it.
  general_.language = languages_.language();

  job_model_ = new JobTableModel(this);
  job_events_ = new JobEventBridge(queue_, this);
  connect(job_events_, &JobEventBridge::jobChanged, this, &MainWindow::onJobChanged);
  // Jobs submitted before the window existed (none today, but the queue is shared) still show.
  for (const auto& snapshot : queue_.Jobs()) job_model_->upsert(snapshot);

  // The operator's workflow is the central area; the installation facts stay one tab away.
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("centralTabs"));
  tabs_->setDocumentMode(true);
  welcome_ = new WelcomePanel(job_model_, settings_.fileName(), tabs_);
  setCentralWidget(tabs_);
  createWorkflow();
  tabs_->addTab(welcome_, QString());
  jobs_dock_ = new JobsDock(job_model_, queue_, this);
  addDockWidget(Qt::BottomDockWidgetArea, jobs_dock_);
  log_dock_ = new LogDock(this);
  addDockWidget(Qt::BottomDockWidgetArea, log_dock_);
  splitDockWidget(jobs_dock_, log_dock_, Qt::Horizontal);
  resizeDocks({jobs_dock_, log_dock_}, {3, 2}, Qt::Horizontal);
  resizeDocks({jobs_dock_}, {300}, Qt::Vertical);

  createActions();
  createMenus();
  createToolBar();
  jobs_status_ = new QLabel(this);
  statusBar()->addPermanentWidget(jobs_status_);
  connect(job_model_, &JobTableModel::summaryChanged, this, &MainWindow::updateStatus);
  connect(welcome_, &WelcomePanel::selfTestRequested, this, [this] { runSelfTest(); });
  connect(welcome_, &WelcomePanel::openDataFolderRequested, this, &MainWindow::openDataFolder);
  connect(&languages_, &LanguageManager::languageChanged, this, [this](const QString& code) {
    for (QAction* action : language_group_->actions()) action->setChecked(action->data() == code);
  });

  applyGeneralSettings(general_);
  retranslateUi();
  resize(1280, 820);
  restoreGeometry(settings_.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings_.value(QStringLiteral("window/state")).toByteArray());
}

MainWindow::~MainWindow() {
  // Live view callbacks end before the rig they run on goes away.
  if (capture_panel_) capture_panel_->livePreview()->stop();
}

void MainWindow::createWorkflow() {
  CaptureSessionOptions options;
  options.db_path = settings_.value(QStringLiteral("capture/db_path")).toString().toStdString();
  options.simulated_scale = settings_.value(QStringLiteral("capture/simulated_scale"), 0.5).toDouble();
  // A read-only or damaged results database is said so before anything uses it.
  const StartupDatabase database =
      ResolveDatabaseAtStartup(options.db_path.empty() ? ResultsStore::DefaultPath() : options.db_path, this);
  if (database.quit) {
    QMetaObject::invokeMethod(qApp, &QCoreApplication::quit, Qt::QueuedConnection);
    return;
  }
  options.db_path = database.path;
  options.read_only_reason = database.read_only_reason;
  try {
    capture_session_ = new CaptureSession(queue_, *job_events_, options, this);
  } catch (const Error& e) {
    FQA_LOG_ERROR << "the camera rig cannot be set up: " << e.what();
    return;
  }
  capture_panel_ = new CapturePanel(*capture_session_, settings_, tabs_);
  result_panel_ = new ResultPanel(tabs_);
  history_panel_ = new HistoryPanel(tabs_);
  const QString db = QString::fromStdString(capture_session_->dbPath());
  history_panel_->setDatabase(db);
  history_panel_->refresh();
  tabs_->addTab(capture_panel_, QString());
  tabs_->addTab(result_panel_, QString());
  tabs_->addTab(history_panel_, QString());

  connect(capture_panel_, &CapturePanel::captureStarted, this, [this] {
    jobs_dock_->show();
    jobs_dock_->raise();
  });
  connect(capture_session_, &CaptureSession::gradeFinished, this, [this](const QString& code, const QString& db_path) {
    result_panel_->showSpecimen(db_path, code);
    history_panel_->refresh();
    // Not while the operator is typing the next specimen's ID: that would steal the scanner's keys.
    if (capture_panel_->specimen().code.empty()) tabs_->setCurrentWidget(result_panel_);
  });
  connect(capture_session_, &CaptureSession::gradeFailed, this, [this](const QString& code, const QString& message) {
    result_panel_->showFailure(code, message);
    if (capture_panel_->specimen().code.empty()) tabs_->setCurrentWidget(result_panel_);
  });
  connect(result_panel_, &ResultPanel::gradeOverridden, this, [this] { history_panel_->refresh(); });
  connect(history_panel_, &HistoryPanel::rowOpened, this, [this](const ResultRow& row, const QString& db_path) {
    result_panel_->showRow(row, db_path);
    tabs_->setCurrentWidget(result_panel_);
  });
  // Re-grades from the history, the manager's export, repeatability studies.
  new WorkflowLinks(queue_, *job_events_, *capture_session_, *result_panel_, *history_panel_, this);
}

void MainWindow::showInstallation() { tabs_->setCurrentWidget(welcome_); }

void MainWindow::showCalibrationWizard() {
  if (!capture_session_) {
    FQA_LOG_ERROR << "calibration needs the camera rig, which could not be set up (see the log above)";
    return;
  }
  // A camera streams to one viewer at a time: the wizard's preview replaces the capture tab's.
  if (capture_panel_) capture_panel_->livePreview()->stop();
  StereoRig& rig = capture_session_->rig();
  auto* wizard = new CalibWizard(queue_, rig.left_device(), rig.right_device(), capture_session_->simulatedRig(), {}, this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  wizard->open();
}

void MainWindow::createActions() {
  QStyle* s = style();
  open_folder_action_ = new QAction(s->standardIcon(QStyle::SP_DirOpenIcon), QString(), this);
  connect(open_folder_action_, &QAction::triggered, this, &MainWindow::openDataFolder);
  export_action_ = new QAction(s->standardIcon(QStyle::SP_DialogSaveButton), QString(), this);
  export_action_->setObjectName(QStringLiteral("exportReportsAction"));
  export_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  // The same export dialog as the History tab's button, on that tab's filters.
  if (history_panel_) connect(export_action_, &QAction::triggered, history_panel_, &HistoryPanel::requestExport);
  else export_action_->setEnabled(false);
  quit_action_ = new QAction(this);
  quit_action_->setShortcut(QKeySequence::Quit);
  quit_action_->setMenuRole(QAction::QuitRole);
  connect(quit_action_, &QAction::triggered, this, &QWidget::close);

  self_test_action_ = new QAction(s->standardIcon(QStyle::SP_MediaPlay), QString(), this);
  self_test_action_->setObjectName(QStringLiteral("selfTestAction"));
  connect(self_test_action_, &QAction::triggered, this, [this] { runSelfTest(); });
  grade_models_action_ = new QAction(this);
  grade_models_action_->setObjectName(QStringLiteral("gradeModelsAction"));
  connect(grade_models_action_, &QAction::triggered, this, [this] { showGradeModels(); });
  // No stock icon says "settings"; a text-only button reads better than a borrowed one.
  settings_action_ = new QAction(this);
  settings_action_->setShortcut(QKeySequence::Preferences);
  settings_action_->setMenuRole(QAction::PreferencesRole);
  connect(settings_action_, &QAction::triggered, this, &MainWindow::showSettings);

  about_action_ = new QAction(s->standardIcon(QStyle::SP_MessageBoxInformation), QString(), this);
  about_action_->setMenuRole(QAction::AboutRole);
  connect(about_action_, &QAction::triggered, this, &MainWindow::showAbout);
  installation_action_ = new QAction(this);
  installation_action_->setObjectName(QStringLiteral("installationAction"));
  connect(installation_action_, &QAction::triggered, this, &MainWindow::showInstallation);
  about_qt_action_ = new QAction(this);
  about_qt_action_->setMenuRole(QAction::AboutQtRole);
  connect(about_qt_action_, &QAction::triggered, qApp, &QApplication::aboutQt);

  language_group_ = new QActionGroup(this);
  language_group_->setExclusive(true);
  for (const auto& choice : LanguageManager::available()) {
    auto* action = new QAction(choice.native_name, language_group_);
    action->setCheckable(true);
    action->setData(choice.code);
    action->setChecked(choice.code == languages_.language());
    connect(action, &QAction::triggered, this, [this, code = choice.code] { setLanguage(code); });
  }
}

void MainWindow::createMenus() {
  file_menu_ = menuBar()->addMenu(QString());
  file_menu_->setObjectName(QStringLiteral("fileMenu"));
  file_menu_->addAction(open_folder_action_);
  file_menu_->addAction(export_action_);
  file_menu_->addSeparator();
  file_menu_->addAction(quit_action_);

  view_menu_ = menuBar()->addMenu(QString());
  view_menu_->setObjectName(QStringLiteral("viewMenu"));
  view_menu_->addAction(jobs_dock_->toggleViewAction());
  view_menu_->addAction(log_dock_->toggleViewAction());
  view_menu_->addSeparator();
  language_menu_ = view_menu_->addMenu(QString());
  language_menu_->setObjectName(QStringLiteral("languageMenu"));
  language_menu_->addActions(language_group_->actions());

  tools_menu_ = menuBar()->addMenu(QString());
  tools_menu_->setObjectName(QStringLiteral("toolsMenu"));
  calibrate_action_ = tools_menu_->addAction(QString(), this, [this] { showCalibrationWizard(); });
  calibrate_action_->setObjectName(QStringLiteral("calibrateAction"));
  tools_menu_->addAction(self_test_action_);
  tools_menu_->addAction(grade_models_action_);
  tools_menu_->addSeparator();
  tools_menu_->addAction(settings_action_);

  help_menu_ = menuBar()->addMenu(QString());
  help_menu_->setObjectName(QStringLiteral("helpMenu"));
  help_menu_->addAction(installation_action_);
  help_menu_->addSeparator();
  help_menu_->addAction(about_action_);
  help_menu_->addAction(about_qt_action_);
}

void MainWindow::createToolBar() {
  toolbar_ = addToolBar(QString());
  toolbar_->setObjectName(QStringLiteral("mainToolBar"));
  toolbar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar_->setMovable(false);
  toolbar_->addAction(self_test_action_);
  toolbar_->addAction(open_folder_action_);
  toolbar_->addAction(export_action_);
  toolbar_->addSeparator();
  toolbar_->addAction(settings_action_);
  view_menu_->insertAction(view_menu_->actions().value(2), toolbar_->toggleViewAction());
}

JobId MainWindow::runSelfTest() {
  const JobId id = queue_.Submit(MakeSelfTestJob(general_.data_folder.toStdString()));
  jobs_dock_->show();
  jobs_dock_->raise();
  return id;
}

ModelsWindow* MainWindow::showGradeModels() {
  if (!models_window_) {
    const QString db = capture_session_ ? QString::fromStdString(capture_session_->dbPath())
                                        : QString::fromStdString(ResultsStore::DefaultPath());
    models_window_ = new ModelsWindow(queue_, db, this);
    models_window_->setWindowFlag(Qt::Window);
  }
  models_window_->show();
  models_window_->raise();
  models_window_->activateWindow();
  return models_window_;
}

void MainWindow::showSettings() {
  SettingsDialog dialog(settings_, this);
  if (dialog.exec() != QDialog::Accepted) return;
  applyGeneralSettings(dialog.general());
  FQA_LOG_INFO << "settings saved to " << settings_.fileName().toStdString();
}

void MainWindow::showAbout() {
  AboutDialog dialog(this);
  dialog.exec();
}

void MainWindow::setLanguage(const QString& code) {
  if (!languages_.setLanguage(code)) return;
  general_.language = languages_.language();
  settings_.setValue(QStringLiteral("general/language"), general_.language);
}

void MainWindow::applyGeneralSettings(const GeneralSettings& general) {
  general_ = general;
  SetStderrLogLevel(general_.log_level);
  log_dock_->setMinimumLevel(general_.log_level);
  if (general_.language != languages_.language()) languages_.setLanguage(general_.language);
  welcome_->setGeneralSettings(general_);
  if (result_panel_) {
    ReportOptions report;
    if (!general_.lab_name.isEmpty()) report.lab_name = general_.lab_name.toStdString();
    result_panel_->setReportOptions(report);
  }
  retranslateUi();
}

void MainWindow::openDataFolder() {
  QDir().mkpath(general_.data_folder);
  if (!QDesktopServices::openUrl(QUrl::fromLocalFile(general_.data_folder))) {
    FQA_LOG_WARNING << "no file manager could open " << general_.data_folder.toStdString();
  }
}

void MainWindow::onJobChanged(const JobSnapshot& snapshot) {
  job_model_->upsert(snapshot);
  if (snapshot.state == JobState::kDone) {
    statusBar()->showMessage(tr("%1 finished in %2")
                                 .arg(QString::fromStdString(snapshot.name),
                                      JobTableModel::elapsedText(snapshot.elapsed_ms())),
                             8000);
  } else if (snapshot.state == JobState::kFailed) {
    statusBar()->showMessage(tr("%1 failed: %2")
                                 .arg(QString::fromStdString(snapshot.name),
                                      QString::fromStdString(snapshot.error)),
                             15000);
  }
}

void MainWindow::updateStatus() { jobs_status_->setText(welcome_->jobsSummaryText()); }

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QMainWindow::changeEvent(event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  settings_.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings_.setValue(QStringLiteral("window/state"), saveState());
  // Jobs stop at their next cancellation point; the queue's owner joins the workers.
  queue_.CancelAll();
  event->accept();
}

void MainWindow::retranslateUi() {
  setWindowTitle(general_.lab_name.isEmpty()
                     ? tr("FabricQA")
                     : tr("FabricQA - %1").arg(general_.lab_name));
  file_menu_->setTitle(tr("&File"));
  calibrate_action_->setText(tr("&Calibrate the Rig..."));
  calibrate_action_->setStatusTip(tr("Calibrate both cameras and the pair with a printed target, step by step"));
  open_folder_action_->setText(tr("&Open Data Folder"));
  open_folder_action_->setStatusTip(tr("Show the folder where sessions and results are kept"));
  export_action_->setText(tr("&Export Reports..."));
  export_action_->setStatusTip(
      tr("One PDF summary report and a CSV of a date range, lot and method (the History tab's filters)"));
  quit_action_->setText(tr("&Quit"));
  view_menu_->setTitle(tr("&View"));
  language_menu_->setTitle(tr("&Language"));
  toolbar_->setWindowTitle(tr("Toolbar"));
  tools_menu_->setTitle(tr("&Tools"));
  self_test_action_->setText(tr("&Self-test"));
  self_test_action_->setStatusTip(
      tr("Check the resources folder, the data folder and the image codecs in a short job"));
  grade_models_action_->setText(tr("&Grade Models..."));
  grade_models_action_->setStatusTip(
      tr("Installed grade models, their fit, and refitting them from rated specimens"));
  settings_action_->setText(tr("S&ettings..."));
  settings_action_->setStatusTip(tr("Language, lab name, data folder, log level and job queue"));
  help_menu_->setTitle(tr("&Help"));
  about_action_->setText(tr("&About FabricQA"));
  about_qt_action_->setText(tr("About &Qt"));
  installation_action_->setText(tr("&Installation and Paths"));
  if (capture_panel_) {
    tabs_->setTabText(tabs_->indexOf(capture_panel_), tr("Capture && Grade"));
    tabs_->setTabText(tabs_->indexOf(result_panel_), tr("Results"));
    tabs_->setTabText(tabs_->indexOf(history_panel_), tr("History"));
  }
  tabs_->setTabText(tabs_->indexOf(welcome_), tr("Installation"));
  for (QAction* action : {self_test_action_, open_folder_action_, export_action_, settings_action_}) {
    action->setIconText(ToolbarText(action->text()));
  }
  updateStatus();
}

}  // namespace fabricqa::ui
