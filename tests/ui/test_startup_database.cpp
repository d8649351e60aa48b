// The startup path of the workstation against a results database it must not write: the real
// MainWindow is built on a read-only file and on a damaged one, the message boxes it raises are
// answered as an operator would (by clicking their buttons), and the outcome is checked on disk
// and in the window. Also File > Export Reports..., which opens the manager's export dialog, and
// the results panel's fuzzing grade card and result warnings, and the fuzzing grade's column and
// filter in the history.
#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLayout>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "core/common/atomic_file.h"
#include "core/jobs/job_queue.h"
#include "core/store/results_store.h"
#include "tests/ui/ui_test_main.h"
#include "ui/capture/capture_panel.h"
#include "ui/capture/capture_session.h"
#include "ui/i18n/language_manager.h"
#include "ui/main_window.h"
#include "ui/results/export_dialog.h"
#include "ui/results/history_panel.h"
#include "ui/results/result_panel.h"
#include "ui/results/workflow_links.h"

using namespace fabricqa;
using namespace fabricqa::ui;
namespace fs = std::filesystem;

namespace {

void AddGraded(const std::string& db, const std::string& code) {
  auto store = ResultsStore::Open(db);
  SpecimenRecord s;
  s.code = code;
  s.lot = "LOT-1";
  s.test_method = "AATCC TM124";
  CaptureRecord c;
  c.specimen_id = store->AddSpecimen(s);
  c.left_path = "/x/l.png";
  c.right_path = "/x/r.png";
  c.left_sha256 = std::string(64, 'a');
  c.right_sha256 = std::string(64, 'b');
  MeasurementRecord m;
  m.capture_id = store->AddCapture(c);
  m.software_version = "test";
  m.valid_fraction = 0.9;
  m.result_json = "{}";
  m.grades = {{0, "AATCC TM124", 3.5, 3.4, "m"}};
  store->AddMeasurement(m);
}

// Answers each message box that opens, in order, by clicking the button with the given text
// (mnemonics ignored). A box nobody expected is recorded and closed, so a wrong path fails the
// test instead of hanging it.
class ModalAnswerer : public QObject {
 public:
  explicit ModalAnswerer(QStringList buttons) : buttons_(std::move(buttons)) {
    connect(&timer_, &QTimer::timeout, this, &ModalAnswerer::poll);
    timer_.start(20);
  }
  QStringList titles, texts, unexpected;
  bool allAnswered() const { return buttons_.isEmpty(); }

 private:
  void poll() {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || !box->isVisible() || box == answered_) return;
    answered_ = box;
    titles << box->windowTitle();
    texts << box->text();
    if (buttons_.isEmpty()) {
      unexpected << box->windowTitle();
      box->reject();
      return;
    }
    const QString wanted = buttons_.takeFirst();
    for (QAbstractButton* button : box->buttons()) {
      if (button->text().remove(QLatin1Char('&')) == wanted) {
        button->click();
        return;
      }
    }
    unexpected << box->windowTitle() + QStringLiteral(": no button ") + wanted;
    box->reject();
  }

  QStringList buttons_;
  QTimer timer_;
  QPointer<QMessageBox> answered_;
};

// Root writes files whatever their mode bits say: the immutable attribute is what makes a file
// read-only for it. False when neither works (a file system without the attribute).
bool MakeReadOnly(const std::string& path) {
  if (::chmod(path.c_str(), 0444) != 0) return false;
  if (::geteuid() != 0) return true;
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  int flags = 0;
  bool ok = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
  flags |= FS_IMMUTABLE_FL;
  ok = ok && ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
  ::close(fd);
  return ok && ::access(path.c_str(), W_OK) != 0;
}

void MakeWritable(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    int flags = 0;
    if (::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0 && (flags & FS_IMMUTABLE_FL)) {
      flags &= ~FS_IMMUTABLE_FL;
      ::ioctl(fd, FS_IOC_SETFLAGS, &flags);
    }
    ::close(fd);
  }
  ::chmod(path.c_str(), 0644);
}

QStringList FilesIn(const QString& dir) { return QDir(dir).entryList(QDir::Files, QDir::Name); }

}  // namespace

class TestStartupDatabase : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
    QDir().mkpath(dir_->filePath(QStringLiteral("db")));
    db_ = dir_->filePath(QStringLiteral("db/results.sqlite")).toStdString();
    settings_ = std::make_unique<QSettings>(dir_->filePath(QStringLiteral("fabricqa.conf")), QSettings::IniFormat);
    settings_->setValue(QStringLiteral("general/language"), QStringLiteral("en"));
    settings_->setValue(QStringLiteral("general/data_folder"), dir_->filePath(QStringLiteral("data")));
    settings_->setValue(QStringLiteral("capture/db_path"), QString::fromStdString(db_));
  }
  void cleanup() {
    if (fs::exists(db_)) MakeWritable(db_);
  }

  void readOnlyDatabaseOpensReadOnlyWithCapturesDisabled() {
    AddGraded(db_, "RO-1");
    QVERIFY(!fs::exists(db_ + "-wal"));  // closed: everything is in the file itself
    const std::string before = ReadFileBytes(db_);
    if (!MakeReadOnly(db_)) QSKIP("cannot make a file read-only here (root on a file system without chattr +i)");

    ModalAnswerer answers({QStringLiteral("OK")});
    JobQueue queue;
    LanguageManager languages;
    {
      MainWindow window(queue, *settings_, languages);
      QVERIFY(answers.allAnswered());
      QVERIFY2(answers.unexpected.isEmpty(), qPrintable(answers.unexpected.join(QStringLiteral("; "))));
      QCOMPARE(answers.titles.value(0), QStringLiteral("Results database is read-only"));
      QVERIFY2(answers.texts.value(0).contains(QString::fromStdString(db_)), qPrintable(answers.texts.value(0)));

      QVERIFY(window.captureSession() && window.capturePanel());
      QVERIFY(window.captureSession()->readOnlyReason().contains(QStringLiteral("read-only")));
      auto* capture = window.capturePanel()->findChild<QPushButton*>(QStringLiteral("captureButton"));
      QVERIFY(capture);
      QVERIFY(!capture->isEnabled());
      QVERIFY2(window.capturePanel()->statusLabel()->text().contains(QStringLiteral("read-only")),
               qPrintable(window.capturePanel()->statusLabel()->text()));
      // Enter from a barcode scanner does not get round the disabled button.
      window.capturePanel()->setSpecimenCode(QStringLiteral("RO-2"));
      QVERIFY(!window.capturePanel()->captureAndGrade());
      // Browsing works: the stored specimen is in the history.
      QVERIFY(window.historyPanel()->refresh());
      QCOMPARE(window.historyPanel()->rows().size(), std::size_t(1));
      QCOMPARE(window.historyPanel()->rows()[0].specimen.code, std::string("RO-1"));
      QCoreApplication::processEvents();
    }
    QCOMPARE(ReadFileBytes(db_), before);
  }

  void damagedDatabaseStartsANewFileWithTheOldOneRenamedAside() {
    const std::string garbage(8192, '\x5a');
    WriteFileAtomically(db_, garbage);
    const QString folder = QString::fromStdString(fs::path(db_).parent_path().string());

    ModalAnswerer answers({QStringLiteral("Start a new database"), QStringLiteral("OK")});
    JobQueue queue;
    LanguageManager languages;
    MainWindow window(queue, *settings_, languages);
    QVERIFY(answers.allAnswered());
    QVERIFY2(answers.unexpected.isEmpty(), qPrintable(answers.unexpected.join(QStringLiteral("; "))));
    QCOMPARE(answers.titles.value(0), QStringLiteral("Results database cannot be used"));
    QVERIFY2(answers.texts.value(0).contains(QStringLiteral("damaged")), qPrintable(answers.texts.value(0)));
    QCOMPARE(answers.titles.value(1), QStringLiteral("New results database"));

    // The damaged bytes are kept under a new name, said in the second box.
    QString aside;
    for (const QString& name : FilesIn(folder)) {
      if (name.startsWith(QStringLiteral("results.sqlite.damaged-"))) aside = QDir(folder).filePath(name);
    }
    QVERIFY2(!aside.isEmpty(), qPrintable(FilesIn(folder).join(QStringLiteral(", "))));
    QCOMPARE(ReadFileBytes(aside.toStdString()), garbage);
    QVERIFY2(answers.texts.value(1).contains(aside), qPrintable(answers.texts.value(1)));

    // The window runs on a new, writable database at the old path.
    QVERIFY(window.captureSession() && window.capturePanel());
    QVERIFY(window.captureSession()->readOnlyReason().isEmpty());
    QCOMPARE(window.captureSession()->dbPath(), db_);
    AddGraded(db_, "NEW-1");
    std::string problem;
    QVERIFY2(ResultsStore::Open(db_)->CheckIntegrity(&problem), problem.c_str());
    QVERIFY(window.historyPanel()->refresh());
    QCOMPARE(window.historyPanel()->rows().size(), std::size_t(1));
    QCOMPARE(window.historyPanel()->rows()[0].specimen.code, std::string("NEW-1"));
    QCOMPARE(ReadFileBytes(aside.toStdString()), garbage);
  }

  void fileMenuOpensTheManagersExport() {
    AddGraded(db_, "EX-1");
    JobQueue queue;
    LanguageManager languages;
    MainWindow window(queue, *settings_, languages);
    auto* action = window.findChild<QAction*>(QStringLiteral("exportReportsAction"));
    QVERIFY(action);
    QVERIFY(action->isEnabled());
    QCOMPARE(action->text(), QStringLiteral("&Export Reports..."));
    QCOMPARE(action->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_E));
    QVERIFY(window.findChild<QMenu*>(QStringLiteral("fileMenu"))->actions().contains(action));
    QVERIFY(window.findChild<QToolBar*>(QStringLiteral("mainToolBar"))->actions().contains(action));

    auto* links = window.findChild<WorkflowLinks*>(QStringLiteral("workflowLinks"));
    QVERIFY(links);
    QVERIFY(!links->exportDialog());
    action->trigger();
    QVERIFY(links->exportDialog());
    QTRY_VERIFY(links->exportDialog()->isVisible());
    // On the History tab's filters, without its specimen (a report covers a range).
    QCOMPARE(links->exportDialog()->query().lot, window.historyPanel()->query().lot);
    QVERIFY(links->exportDialog()->query().specimen_code.empty());
    // A second time raises the same dialog instead of opening another.
    ExportDialog* first = links->exportDialog();
    action->trigger();
    QCOMPARE(links->exportDialog(), first);
    first->close();
  }

  void resultPanelShowsTheFuzzingGrade() {
    AddGraded(db_, "FZ-1");
    {
      auto store = ResultsStore::Open(db_);
      ResultQuery q;
      q.specimen_code = "FZ-1";
      MeasurementRecord m = store->Query(q).at(0).measurement;
      for (auto& g : m.grades) g.id = 0;
      m.grades.push_back({0, "Cotton Incorporated fuzzing scale", 4, 0.7, "fuzzing_cotton_v1"});
      store->AddRegrade(m);
      // Stored before fuzzing grades had a record: only result.json has it.
      AddGraded(db_, "FZ-2");
      q.specimen_code = "FZ-2";
      m = store->Query(q).at(0).measurement;
      for (auto& g : m.grades) g.id = 0;
      m.result_json = R"({"fuzzing":{"grade":{"value":2,"standard":"Cotton Incorporated fuzzing scale"}}})";
      store->AddRegrade(m);
    }
    auto grade_texts = [](const ResultPanel& panel) {
      QStringList texts;
      for (auto* label : panel.findChildren<QLabel*>(QStringLiteral("gradeValue"))) texts << label->text();
      texts.sort();
      return texts;
    };
    ResultPanel panel;
    QVERIFY(panel.showSpecimen(QString::fromStdString(db_), QStringLiteral("FZ-1")));
    QCOMPARE(grade_texts(panel), (QStringList{QStringLiteral("F4"), QStringLiteral("SA-3.5")}));
    QCOMPARE(panel.findChildren<QPushButton*>(QStringLiteral("overrideButton")).size(), 2);
    QVERIFY(panel.overrideGrade(QStringLiteral("Cotton Incorporated fuzzing scale"), 3, QStringLiteral("sup"),
                                QStringLiteral("fuzz seen on the back"), nullptr));
    QCOMPARE(grade_texts(panel), (QStringList{QStringLiteral("F3"), QStringLiteral("SA-3.5")}));

    QVERIFY(panel.showSpecimen(QString::fromStdString(db_), QStringLiteral("FZ-2")));
    QCOMPARE(grade_texts(panel), (QStringList{QStringLiteral("F2"), QStringLiteral("SA-3.5")}));
    QCOMPARE(panel.findChildren<QPushButton*>(QStringLiteral("overrideButton")).size(), 1);  // not overridable
  }

  void resultPanelShowsTheResultWarningsAboveTheGrades() {
    AddGraded(db_, "WARN-1");
    AddGraded(db_, "QUIET-1");
    const std::string coarse =
        "height map spacing 0.40 mm per sample is coarser than the 0.25 mm the grades need: the grades are not reliable";
    {
      auto store = ResultsStore::Open(db_);
      ResultQuery q;
      q.specimen_code = "WARN-1";
      MeasurementRecord m = store->Query(q).at(0).measurement;
      for (auto& g : m.grades) g.id = 0;
      m.result_json = "{\"warnings\": [\"" + coarse + "\"]}";
      store->AddRegrade(m);
    }
    ResultPanel panel;
    QVERIFY(panel.showSpecimen(QString::fromStdString(db_), QStringLiteral("WARN-1")));
    const auto labels = panel.findChildren<QLabel*>(QStringLiteral("gradeWarning"));
    QCOMPARE(labels.size(), 1);
    QVERIFY2(labels[0]->text().contains(QStringLiteral("0.40 mm per sample")), qPrintable(labels[0]->text()));
    QVERIFY2(labels[0]->text().contains(QStringLiteral("Warning")), qPrintable(labels[0]->text()));
    // Above the grade cards: the first thing in the grades area.
    QWidget* grades = labels[0]->parentWidget();
    QCOMPARE(grades->layout()->itemAt(0)->widget(), static_cast<QWidget*>(labels[0]));
    QCOMPARE(panel.gradeText(QStringLiteral("AATCC TM124")), QStringLiteral("SA-3.5"));  // still shown
    // A result without warnings has none, and the label goes with the row.
    QVERIFY(panel.showSpecimen(QString::fromStdString(db_), QStringLiteral("QUIET-1")));
    QVERIFY(panel.findChildren<QLabel*>(QStringLiteral("gradeWarning")).isEmpty());
  }

  void historyShowsAndFiltersTheFuzzingGrade() {
    AddGraded(db_, "HF-4");    // F4, as its own grade record
    AddGraded(db_, "HF-2");    // F2, only in result.json (stored before the grade had a record)
    AddGraded(db_, "HF-NONE");  // no fuzzing model graded it
    {
      auto store = ResultsStore::Open(db_);
      for (const char* code : {"HF-4", "HF-2"}) {
        ResultQuery q;
        q.specimen_code = code;
        MeasurementRecord m = store->Query(q).at(0).measurement;
        for (auto& g : m.grades) g.id = 0;
        if (std::string(code) == "HF-4") {
          m.grades.push_back({0, "Cotton Incorporated fuzzing scale", 4, 0.7, "fuzzing_cotton_v1"});
        } else {
          m.result_json = R"({"fuzzing":{"grade":{"value":2,"standard":"Cotton Incorporated fuzzing scale"}}})";
        }
        store->AddRegrade(m);
      }
    }
    HistoryPanel history;
    history.setDatabase(QString::fromStdString(db_));
    QVERIFY(history.refresh());
    QTableWidget* table = history.table();
    int fuzzing = -1;
    for (int c = 0; c < table->columnCount(); ++c) {
      if (table->horizontalHeaderItem(c)->text() == QLatin1String("Fuzzing")) fuzzing = c;
    }
    QVERIFY(fuzzing >= 0);
    QCOMPARE(table->rowCount(), 3);
    QMap<QString, QString> shown;
    for (int r = 0; r < table->rowCount(); ++r) {
      shown[table->item(r, 1)->text()] = table->item(r, fuzzing) ? table->item(r, fuzzing)->text() : QString();
    }
    QCOMPARE(shown.value(QStringLiteral("HF-4")), QStringLiteral("F4"));
    QCOMPARE(shown.value(QStringLiteral("HF-2")), QStringLiteral("F2"));
    QCOMPARE(shown.value(QStringLiteral("HF-NONE")), QString());

    // The grade filter on the fuzzing scale: its boxes offer F1..F6, the whole scale at first.
    auto* scale = history.findChild<QComboBox*>(QStringLiteral("historyGradeScaleCombo"));
    auto* from = history.findChild<QComboBox*>(QStringLiteral("historyGradeMinCombo"));
    auto* to = history.findChild<QComboBox*>(QStringLiteral("historyGradeMaxCombo"));
    QVERIFY(scale && from && to);
    QVERIFY(!from->isEnabled());
    scale->setCurrentIndex(scale->findText(QStringLiteral("Fuzzing (Cotton Inc.)")));
    QVERIFY(from->isEnabled());
    QCOMPARE(from->count(), 6);
    QCOMPARE(from->itemText(0), QStringLiteral("F1"));
    QCOMPARE(to->currentText(), QStringLiteral("F6"));
    QVERIFY(history.refresh());
    // The store filters on grade records: HF-2's grade, only in its result.json, is shown but not
    // filtered on (such rows can be re-graded to get a record).
    QCOMPARE(history.rows().size(), std::size_t(1));
    QCOMPARE(history.rows()[0].specimen.code, std::string("HF-4"));
    from->setCurrentIndex(from->findText(QStringLiteral("F5")));
    QVERIFY(history.refresh());
    QVERIFY(history.rows().empty());
    from->setCurrentIndex(from->findText(QStringLiteral("F3")));
    to->setCurrentIndex(to->findText(QStringLiteral("F4")));
    QVERIFY(history.refresh());
    QCOMPARE(history.rows().size(), std::size_t(1));
    QCOMPARE(history.query().grade_min, std::optional<double>(3));
    QCOMPARE(history.query().grade_max, std::optional<double>(4));
    // An override counts: HF-4 overridden to F2 leaves the F3..F4 range.
    {
      auto store = ResultsStore::Open(db_);
      for (const GradeRecord& g : history.rows()[0].measurement.grades) {
        if (g.standard == "Cotton Incorporated fuzzing scale") store->OverrideGrade(g.id, 2, "sup", "fuzz on the back");
      }
    }
    QVERIFY(history.refresh());
    QVERIFY(history.rows().empty());
    // The smoothness scale filters as before, and "any" drops the grade bounds.
    scale->setCurrentIndex(scale->findText(QStringLiteral("Smoothness (AATCC TM124)")));
    QCOMPARE(from->itemText(0), QStringLiteral("SA-1"));
    QVERIFY(history.refresh());
    QCOMPARE(history.rows().size(), std::size_t(3));
    from->setCurrentIndex(from->findText(QStringLiteral("SA-4")));
    QVERIFY(history.refresh());
    QVERIFY(history.rows().empty());  // all SA-3.5
    scale->setCurrentIndex(0);
    QVERIFY(!history.query().grade_min && history.query().grade_standards.empty());
    QVERIFY(history.refresh());
    QCOMPARE(history.rows().size(), std::size_t(3));
  }

  void damagedDatabaseAndQuitChangesNothing() {
    const std::string garbage(8192, '\x5a');
    WriteFileAtomically(db_, garbage);
    const QString folder = QString::fromStdString(fs::path(db_).parent_path().string());
    const QStringList files_before = FilesIn(folder);

    // The window asks the application to quit through a queued call; it is counted and kept
    // from ending this test program. (Last in this suite all the same.)
    struct QuitWatch : QObject {
      int calls = 0;
      bool eventFilter(QObject* watched, QEvent* event) override {
        if (watched != qApp || event->type() != QEvent::MetaCall) return false;
        ++calls;
        return true;
      }
    } quit_watch;
    qApp->installEventFilter(&quit_watch);
    ModalAnswerer answers({QStringLiteral("Quit")});
    JobQueue queue;
    LanguageManager languages;
    {
      MainWindow window(queue, *settings_, languages);
      QVERIFY(answers.allAnswered());
      QVERIFY2(answers.unexpected.isEmpty(), qPrintable(answers.unexpected.join(QStringLiteral("; "))));
      QCOMPARE(answers.titles.value(0), QStringLiteral("Results database cannot be used"));
      QTRY_VERIFY(quit_watch.calls >= 1);
      // Nothing was built on the file: no capture view, no history.
      QVERIFY(!window.captureSession());
      QVERIFY(!window.historyPanel());
    }
    qApp->removeEventFilter(&quit_watch);
    QCOMPARE(ReadFileBytes(db_), garbage);
    QCOMPARE(FilesIn(folder), files_before);
  }

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<QSettings> settings_;
  std::string db_;
};

FABRICQA_QTEST_MAIN(TestStartupDatabase)
#include "test_startup_database.moc"
