// The Log dock shows what the shared log gets, from any thread, filtered by level.
#include <QComboBox>
#include <QPlainTextEdit>

#include <thread>

#include "core/common/log.h"
#include "tests/ui/ui_test_main.h"
#include "ui/log/log_dock.h"

using namespace fabricqa;
using namespace fabricqa::ui;

class TestLogDock : public QObject {
  Q_OBJECT

 private slots:
  void receivesALineLoggedOnAWorkerThread() {
    LogDock dock;
    std::thread worker([] { FQA_LOG_WARNING << "stereo worker says 42"; });
    worker.join();
    QTRY_VERIFY(dock.view()->toPlainText().contains(QStringLiteral("warning: stereo worker says 42")));
  }

  void levelFilterHidesAndRestoresLines() {
    LogDock dock;
    dock.setMinimumLevel(LogLevel::kWarning);
    FQA_LOG_INFO << "routine line 7";
    FQA_LOG_ERROR << "alarming line 8";
    QTRY_VERIFY(dock.view()->toPlainText().contains(QStringLiteral("alarming line 8")));
    QVERIFY(!dock.view()->toPlainText().contains(QStringLiteral("routine line 7")));
    // Lowering the filter shows the record that was held back.
    dock.findChild<QComboBox*>(QStringLiteral("logLevelCombo"))->setCurrentIndex(int(LogLevel::kDebug));
    QCOMPARE(dock.minimumLevel(), LogLevel::kDebug);
    QVERIFY(dock.view()->toPlainText().contains(QStringLiteral("routine line 7")));
  }

  void stopsListeningWhenDestroyed() {
    {
      LogDock dock;
      FQA_LOG_INFO << "while the dock exists";
    }
    // A record logged after the dock is gone must not reach a dead sink (ASan would object).
    FQA_LOG_INFO << "after the dock is gone";
    QCoreApplication::processEvents();
    LogDock fresh;
    FQA_LOG_INFO << "fresh dock line";
    QTRY_VERIFY(fresh.view()->toPlainText().contains(QStringLiteral("fresh dock line")));
    QVERIFY(!fresh.view()->toPlainText().contains(QStringLiteral("after the dock is gone")));
  }
};

FABRICQA_QTEST_MAIN(TestLogDock)
#include "test_log_dock.moc"
