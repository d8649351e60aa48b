#pragma once
// main() for the GUI test suites: the offscreen platform unless the caller chose one (so the
// suites run without a display and under xvfb-run alike), and user data in a temporary folder so
// a test never writes into the real data or config folders.
#include <QApplication>
#include <QTemporaryDir>
#include <QtTest>

#define FABRICQA_QTEST_MAIN(TestClass)                                                      \
  int main(int argc, char** argv) {                                                         \
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen"); \
    QTemporaryDir user_dirs;                                                                \
    qputenv("XDG_DATA_HOME", (user_dirs.path() + "/data").toUtf8());                        \
    qputenv("XDG_CONFIG_HOME", (user_dirs.path() + "/config").toUtf8());                    \
    qputenv("XDG_CACHE_HOME", (user_dirs.path() + "/cache").toUtf8());                      \
    QApplication app(argc, argv);                                                           \
    TestClass test;                                                                         \
    return QTest::qExec(&test, argc, argv);                                                 \
  }
