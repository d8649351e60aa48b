#pragma once
// The workstation shell: menus, toolbar, status bar, the Jobs and Log docks, Settings, About and
// the language switch. Capabilities (camera preview, calibration, 3D viewer, results) add their
// own docks and menus when they exist; nothing here stands in for them.
#include <QMainWindow>

#include "core/jobs/job_queue.h"
#include "ui/settings/general_settings.h"

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QSettings;
class QTabWidget;
class QToolBar;

namespace fabricqa::ui {

class CapturePanel;
class CaptureSession;
class HistoryPanel;
class JobEventBridge;
class JobTableModel;
class JobsDock;
class LanguageManager;
class LogDock;
class ModelsWindow;
class ResultPanel;
class WelcomePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `queue`, `settings` and `languages` must outlive the window.
  MainWindow(JobQueue& queue, QSettings& settings, LanguageManager& languages,
             QWidget* parent = nullptr);
  ~MainWindow() override;

  // Tools > Self-test; returns the job's id.
  JobId runSelfTest();
  void showSettings();
  void showAbout();
  // Tools > Grade Models: created on first use, on the results store the capture session uses.
  ModelsWindow* showGradeModels();
  void setLanguage(const QString& code);

  JobEventBridge* jobEvents() const { return job_events_; }
  JobTableModel* jobModel() const { return job_model_; }
  JobsDock* jobsDock() const { return jobs_dock_; }
  LogDock* logDock() const { return log_dock_; }
  const GeneralSettings& generalSettings() const { return general_; }
  // The operator's views; null only if the rig could not be set up (the log says why).
  CaptureSession* captureSession() const { return capture_session_; }
  CapturePanel* capturePanel() const { return capture_panel_; }
  ResultPanel* resultPanel() const { return result_panel_; }
  HistoryPanel* historyPanel() const { return history_panel_; }
  QTabWidget* centralTabs() const { return tabs_; }

 protected:
  void changeEvent(QEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void createToolBar();
  void applyGeneralSettings(const GeneralSettings& general);
  void openDataFolder();
  void updateStatus();
  void onJobChanged(const JobSnapshot& snapshot);
  void retranslateUi();
  void createWorkflow();
  void showInstallation();
  void showCalibrationWizard();

  JobQueue& queue_;
  QSettings& settings_;
  LanguageManager& languages_;
  GeneralSettings general_;

  JobEventBridge* job_events_;
  JobTableModel* job_model_;
  JobsDock* jobs_dock_;
  LogDock* log_dock_;
  WelcomePanel* welcome_;
  QTabWidget* tabs_;
  CaptureSession* capture_session_ = nullptr;
  CapturePanel* capture_panel_ = nullptr;
  ResultPanel* result_panel_ = nullptr;
  HistoryPanel* history_panel_ = nullptr;
  ModelsWindow* models_window_ = nullptr;
  QToolBar* toolbar_;
  QLabel* jobs_status_;

  QMenu* file_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QMenu* language_menu_ = nullptr;
  QMenu* tools_menu_ = nullptr;
  QMenu* help_menu_ = nullptr;
  QAction* open_folder_action_ = nullptr;
  QAction* export_action_ = nullptr;  // the manager's export (the History tab's Export button)
  QAction* quit_action_ = nullptr;
  QAction* self_test_action_ = nullptr;
  QAction* grade_models_action_ = nullptr;
  QAction* settings_action_ = nullptr;
  QAction* about_action_ = nullptr;
  QAction* installation_action_ = nullptr;
  QAction* about_qt_action_ = nullptr;
  QAction* calibrate_action_ = nullptr;
  QActionGroup* language_group_ = nullptr;
};

}  // namespace fabricqa::ui
