// fabricqa: the workstation GUI.
//   --quit-after-start   show the window, print the start-up time, quit (start-up check)
//   --screenshot PATH    show the window, run the self-test, save the window as PNG, quit
//   --screenshot-specimen ID  with --screenshot: Capture & Grade simulated specimen ID instead
//                        of the self-test and take the screenshot of its result
//   --language CODE      interface language for this run (en, de, zh_CN)
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>
#include <filesystem>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/paths.h"
#include "core/common/process_memory.h"
#include "core/common/version.h"
#include "core/jobs/job_queue.h"
#include "ui/capture/capture_panel.h"
#include "ui/capture/capture_session.h"
#include "ui/i18n/language_manager.h"
#include "ui/jobs/job_event_bridge.h"
#include "ui/main_window.h"
#include "ui/settings/general_settings.h"
#include "ui/settings/job_queue_settings.h"
#include "ui/settings/option_settings.h"

namespace {

using namespace fabricqa;

bool HasEnv(const char* name) { return !qEnvironmentVariableIsEmpty(name); }

// VTK's render window talks GLX, so under Wayland the GUI runs through XWayland unless the user
// chose a platform explicitly.
void PreferXcbUnderWayland() {
  if (HasEnv("QT_QPA_PLATFORM")) return;
  if (qgetenv("XDG_SESSION_TYPE") == "wayland" || HasEnv("WAYLAND_DISPLAY")) {
    qputenv("QT_QPA_PLATFORM", "xcb");
  }
}

// The 3D viewer needs a core-profile context with depth and stencil; Qt only honours the default
// format if it is set before the application object exists.
void SetDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(format);
}

JobQueueOptions JobQueueOptionsFrom(const QSettings& settings) {
  JobQueueOptions options;
  OptionSet set("jobs");
  ui::DescribeJobQueueOptions(options, set);
  ui::LoadOptionSet(settings, set);
  try {
    options.Check();
  } catch (const Error& e) {
    FQA_LOG_WARNING << "job queue settings in " << settings.fileName().toStdString()
                    << " rejected (" << e.what() << "); using the defaults";
    options = JobQueueOptions{};
  }
  return options;
}

void GrabWindowLater(ui::MainWindow& window, const QString& path) {
  QTimer::singleShot(600, &window, [&window, path] {
    QDir().mkpath(QFileInfo(path).absolutePath());
    const bool saved = window.grab().save(path, "PNG");
    if (saved) {
      std::printf("screenshot: %s\n", qPrintable(QFileInfo(path).absoluteFilePath()));
    } else {
      std::fprintf(stderr, "error: cannot write the screenshot to %s\n", qPrintable(path));
    }
    QApplication::exit(saved ? 0 : static_cast<int>(ErrorKind::kBadInput));
  });
}

// Waits for the self-test to finish, lets the docks repaint, then grabs the window.
void ScheduleScreenshot(ui::MainWindow& window, const QString& path) {
  const JobId id = window.runSelfTest();
  QObject::connect(window.jobEvents(), &ui::JobEventBridge::jobChanged, &window,
                   [&window, path, id](const JobSnapshot& snapshot) {
                     if (snapshot.id != id || !IsFinished(snapshot.state)) return;
                     GrabWindowLater(window, path);
                   });
  // A self-test that hangs must not hang the documentation build with it.
  QTimer::singleShot(120000, &window, [] {
    std::fprintf(stderr, "error: the self-test did not finish within 120 s; no screenshot taken\n");
    QApplication::exit(static_cast<int>(ErrorKind::kInternal));
  });
}

// One simulated Capture & Grade, then the window with its result.
void ScheduleCaptureScreenshot(ui::MainWindow& window, const QString& path, const QString& specimen) {
  if (!window.capturePanel()) {
    std::fprintf(stderr, "error: the capture view is not available (see the log); no screenshot taken\n");
    QTimer::singleShot(0, &window, [] { QApplication::exit(static_cast<int>(ErrorKind::kDevice)); });
    return;
  }
  auto finished = [&window, path] { GrabWindowLater(window, path); };
  QObject::connect(window.captureSession(), &ui::CaptureSession::gradeFinished, &window, finished);
  QObject::connect(window.captureSession(), &ui::CaptureSession::gradeFailed, &window, finished);
  QTimer::singleShot(0, &window, [&window, specimen] {
    window.capturePanel()->setSpecimenCode(specimen);
    if (!window.capturePanel()->captureAndGrade()) {
      std::fprintf(stderr, "error: %s\n", qPrintable(window.capturePanel()->statusLabel()->text()));
      QApplication::exit(static_cast<int>(ErrorKind::kUsage));
    }
  });
  QTimer::singleShot(900000, &window, [] {
    std::fprintf(stderr, "error: Capture & Grade did not finish within 900 s; no screenshot taken\n");
    QApplication::exit(static_cast<int>(ErrorKind::kInternal));
  });
}

}  // namespace

int main(int argc, char** argv) {
  fabricqa::RetainFreedMemory();
  QElapsedTimer startup;
  startup.start();
  PreferXcbUnderWayland();
  if (!HasEnv("QT_QPA_PLATFORM") && !HasEnv("DISPLAY") && !HasEnv("WAYLAND_DISPLAY")) {
    std::fprintf(stderr,
                 "error: no display (DISPLAY and WAYLAND_DISPLAY are unset); run fabricqa-cli for "
                 "headless work or start the GUI under xvfb-run\n");
    return static_cast<int>(ErrorKind::kUsage);
  }
  SetDefaultSurfaceFormat();

  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("FabricQA"));
  QApplication::setApplicationName(QStringLiteral("fabricqa"));
  QApplication::setApplicationDisplayName(QStringLiteral("FabricQA"));
  QApplication::setApplicationVersion(QString::fromLatin1(kVersion));
  QApplication::setDesktopFileName(QStringLiteral("fabricqa"));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("FabricQA workstation: 3D fabric wrinkle and pilling grading"));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption quit_option(QStringLiteral("quit-after-start"),
                                       QStringLiteral("Show the window, print the start-up time and quit."));
  const QCommandLineOption screenshot_option(
      QStringLiteral("screenshot"),
      QStringLiteral("Show the window, run the self-test, save the window to <path> (PNG) and quit."),
      QStringLiteral("path"));
  const QCommandLineOption language_option(QStringLiteral("language"),
                                           QStringLiteral("Interface language for this run: en, de or zh_CN."),
                                           QStringLiteral("code"));
  const QCommandLineOption screenshot_specimen_option(
      QStringLiteral("screenshot-specimen"),
      QStringLiteral("With --screenshot: Capture & Grade simulated specimen <id> first and show its result."),
      QStringLiteral("id"));
  parser.addOptions({quit_option, screenshot_option, screenshot_specimen_option, language_option});
  parser.process(app);

  EnableFileLog(DefaultLogPath());
  FQA_LOG_INFO << "FabricQA " << kVersion << " (" << kGitRevision << ") starting";

  // Settings live in the XDG config folder next to everything else FabricQA keeps.
  QSettings settings(QString::fromStdString(
                         (std::filesystem::path(UserConfigDir()) / "fabricqa.conf").string()),
                     QSettings::IniFormat);
  ui::GeneralSettings general = ui::GeneralSettings::Load(settings);
  SetStderrLogLevel(general.log_level);
  ui::LanguageManager languages;
  const QString language = parser.isSet(language_option) ? parser.value(language_option) : general.language;
  languages.setLanguage(language);

  JobQueue queue(JobQueueOptionsFrom(settings));
  ui::MainWindow window(queue, settings, languages);
  if (parser.isSet(screenshot_option)) window.resize(1400, 900);
  window.show();

  // The first event-loop turn after show(): the window is mapped and painted.
  QTimer::singleShot(0, &window, [&] {
    const qint64 ms = startup.elapsed();
    FQA_LOG_INFO << "started in " << ms << " ms";
    std::printf("startup_ms: %lld\n", static_cast<long long>(ms));
    std::fflush(stdout);
    if (parser.isSet(quit_option)) QApplication::quit();
  });
  if (parser.isSet(screenshot_option)) {
    if (parser.isSet(screenshot_specimen_option)) {
      ScheduleCaptureScreenshot(window, parser.value(screenshot_option), parser.value(screenshot_specimen_option));
    } else {
      ScheduleScreenshot(window, parser.value(screenshot_option));
    }
  }
  return QApplication::exec();
}
