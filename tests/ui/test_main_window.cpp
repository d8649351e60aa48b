// The main window: live language switch, the About box's library list, a real self-test job.
#include <QLineEdit>
#include <QMenu>
#include <QSpinBox>
#include <QSettings>
#include <QTableWidget>

#include <set>

#include "core/jobs/job_queue.h"
#include "tests/ui/ui_test_main.h"
#include "ui/about/about_dialog.h"
#include "ui/i18n/language_manager.h"
#include "ui/jobs/job_table_model.h"
#include "ui/jobs/jobs_dock.h"
#include "ui/main_window.h"
#include "ui/settings/settings_dialog.h"
#include "ui/widgets/option_form.h"

using namespace fabricqa;
using namespace fabricqa::ui;

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    settings_dir_ = std::make_unique<QTemporaryDir>();
    settings_ = std::make_unique<QSettings>(settings_dir_->filePath(QStringLiteral("fabricqa.conf")),
                                            QSettings::IniFormat);
    settings_->setValue(QStringLiteral("general/language"), QStringLiteral("en"));
    settings_->setValue(QStringLiteral("general/data_folder"), settings_dir_->filePath(QStringLiteral("data")));
  }

  void languageSwitchRetranslatesWithoutRestart() {
    JobQueue queue;
    LanguageManager languages;
    MainWindow window(queue, *settings_, languages);
    window.show();
    auto* file_menu = window.findChild<QMenu*>(QStringLiteral("fileMenu"));
    auto* tools_menu = window.findChild<QMenu*>(QStringLiteral("toolsMenu"));
    QVERIFY(file_menu && tools_menu);
    QCOMPARE(file_menu->title(), QStringLiteral("&File"));

    window.setLanguage(QStringLiteral("de"));
    QTRY_COMPARE(file_menu->title(), QStringLiteral("&Datei"));
    QCOMPARE(tools_menu->title(), QStringLiteral("E&xtras"));
    QCOMPARE(window.jobsDock()->windowTitle(), QStringLiteral("Aufträge"));
    QCOMPARE(settings_->value(QStringLiteral("general/language")).toString(), QStringLiteral("de"));

    window.setLanguage(QStringLiteral("zh_CN"));
    QTRY_COMPARE(file_menu->title(), QString::fromUtf8("文件(&F)"));

    window.setLanguage(QStringLiteral("en"));
    QTRY_COMPARE(file_menu->title(), QStringLiteral("&File"));
    QCOMPARE(window.jobsDock()->windowTitle(), QStringLiteral("Jobs"));
  }

  void keepsTheLanguageChosenBeforeTheWindowExisted() {
    // --language de overrides the saved "en": the window must not switch back.
    JobQueue queue;
    LanguageManager languages;
    QVERIFY(languages.setLanguage(QStringLiteral("de")));
    MainWindow window(queue, *settings_, languages);
    QCoreApplication::processEvents();
    QCOMPARE(languages.language(), QStringLiteral("de"));
    QCOMPARE(window.findChild<QMenu*>(QStringLiteral("fileMenu"))->title(), QStringLiteral("&Datei"));
    languages.setLanguage(QStringLiteral("en"));
  }

  void settingsDialogSavesGeneralAndJobOptions() {
    SettingsDialog dialog(*settings_);
    dialog.findChild<QLineEdit*>(QStringLiteral("labNameEdit"))->setText(QStringLiteral("  Prüflabor 3 "));
    auto* form = dialog.findChild<OptionForm*>(QStringLiteral("jobOptionForm"));
    QVERIFY(form);
    auto* workers = qobject_cast<QSpinBox*>(form->editor("analysis_workers"));
    QVERIFY(workers);
    workers->setValue(3);
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QCOMPARE(settings_->value(QStringLiteral("general/lab_name")).toString(), QStringLiteral("Prüflabor 3"));
    QCOMPARE(settings_->value(QStringLiteral("jobs/analysis_workers")).toString(), QStringLiteral("3"));
    QCOMPARE(GeneralSettings::Load(*settings_).lab_name, QStringLiteral("Prüflabor 3"));
  }

  void aboutListsTheLinkedLibraries() {
    AboutDialog about;
    std::set<QString> names;
    for (int row = 0; row < about.table()->rowCount(); ++row) {
      names.insert(about.table()->item(row, 0)->text());
      QVERIFY2(!about.table()->item(row, 1)->text().isEmpty(), qPrintable(about.table()->item(row, 0)->text()));
    }
    for (const char* expected : {"FabricQA", "Qt", "VTK", "OpenCV", "libgphoto2", "libsvm", "Eigen", "SQLite"}) {
      QVERIFY2(names.count(QString::fromLatin1(expected)) == 1, expected);
    }
    QVERIFY(about.versionsText().contains(QStringLiteral("Qt ") + QString::fromLatin1(qVersion())));
  }

  void selfTestRunsToDoneInTheJobsDock() {
    JobQueue queue;
    LanguageManager languages;
    MainWindow window(queue, *settings_, languages);
    const JobId id = window.runSelfTest();
    JobTableModel* model = window.jobModel();
    QTRY_VERIFY_WITH_TIMEOUT(model->rowOf(id) >= 0 && IsFinished(model->jobAt(model->rowOf(id)).state), 30000);
    const JobSnapshot& job = model->jobAt(model->rowOf(id));
    QVERIFY2(job.state == JobState::kDone, job.error.c_str());
    QCOMPARE(job.stage_timings.size(), std::size_t{3});
  }

 private:
  std::unique_ptr<QTemporaryDir> settings_dir_;
  std::unique_ptr<QSettings> settings_;
};

FABRICQA_QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
