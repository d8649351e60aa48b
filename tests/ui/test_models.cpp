// Tools > Grade Models end to end on a temporary results store: measured specimens are added to
// the training set, rated by three observers, refitted in the job queue (smoothness with its
// leave-one-out error, pilling with repeated 3-fold cross-validation); the window shows the core
// functions' numbers before activation; activation installs a new versioned file that the
// registry (and so the grade pipeline) now uses, and the previous model stays.
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/grade/cross_validation.h"
#include "core/grade/model_registry.h"
#include "core/pipeline/grade_specimen.h"
#include "core/store/results_store.h"
#include "tests/ui/ui_test_main.h"
#include "ui/i18n/language_manager.h"
#include "ui/main_window.h"
#include "ui/models/model_summary.h"
#include "ui/models/models_window.h"

using namespace fabricqa;
using namespace fabricqa::ui;
namespace fs = std::filesystem;

namespace {

constexpr double kWholeGrades[] = {5, 4, 3, 2, 1};

// Three specimens per whole grade; wrinkle and pill features drift with the grade (seeded noise).
std::vector<std::int64_t> FillStore(const std::string& path) {
  auto store = ResultsStore::Open(path);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<std::int64_t> ids;
  int n = 0;
  for (double grade : kWholeGrades) {
    for (int k = 0; k < 3; ++k, ++n) {
      SpecimenRecord s;
      s.code = "M-" + std::to_string(n);
      s.test_method = "ASTM D3512";
      CaptureRecord c;
      c.specimen_id = store->AddSpecimen(s);
      c.left_path = c.right_path = "/data/" + s.code + ".png";
      c.left_sha256 = std::string(64, 'a');
      c.right_sha256 = std::string(64, 'b');
      MeasurementRecord m;
      m.capture_id = store->AddCapture(c);
      m.software_version = "test";
      m.valid_fraction = 1;
      m.result_json = "{}";
      const double severity = 5.0 - grade;
      m.features["wrinkle.amplitude_mm"] = 0.2 + 0.5 * severity + noise(rng);
      m.features["wrinkle.sharpness"] = 0.1 + 0.05 * severity + 0.1 * noise(rng);
      m.features["wrinkle.density_mm_per_cm2"] = 2 + 3 * severity + noise(rng);
      m.features["pilling.Rq_mm"] = 0.05 + 0.02 * severity + 0.1 * noise(rng);
      m.features["pilling.Sk"] = 0.3 + 0.4 * severity + noise(rng);
      m.features["pilling.tp"] = 0.01 + 0.02 * severity + 0.05 * noise(rng);
      m.features["pilling.pills_per_cm2"] = 0.5 * severity + noise(rng);
      m.features["pilling.Sa_percent"] = 2.0 * severity + noise(rng);
      m.features["pilling.pill_mean_height_mm"] = 0.1 * severity + 0.1 * noise(rng);
      m.grades.push_back({0, "ASTM D3512", grade, std::nullopt, "pilling_astm_v1"});
      ids.push_back(store->AddMeasurement(m));
    }
  }
  return ids;
}

}  // namespace

class TestModels : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    qputenv("FABRICQA_RESOURCES", FABRICQA_SOURCE_DIR "/resources");
    QVERIFY(dir_.isValid());
    db_ = dir_.filePath(QStringLiteral("results.sqlite"));
    ids_ = FillStore(db_.toStdString());
    queue_ = std::make_unique<JobQueue>();
  }

  void listsTheShippedModelsWithTheirFit() {
    ModelsWindow window(*queue_, db_);
    window.selectScale(QStringLiteral("tm124"));
    QCOMPARE(window.installedTable()->rowCount(), 1);
    QCOMPARE(window.installedTable()->item(0, 1)->text(), QStringLiteral("active"));
    const SmoothnessModel shipped = ReadSmoothnessModel(FABRICQA_SOURCE_DIR "/resources/models/smoothness_tm124_v1.json");
    QVERIFY2(window.detailsText().contains(ModelSummary::grades(shipped.fit.loo_rmse)), qPrintable(window.detailsText()));
    window.selectScale(QStringLiteral("astm"));
    QCOMPARE(window.installedTable()->rowCount(), 1);
    const Json shipped_cv = *GradeModel::Load(FABRICQA_SOURCE_DIR "/resources/models/pilling_astm_v1.json")
                                 .cross_validation()
                                 .Find("within_half_grade");
    QVERIFY2(window.detailsText().contains(
                 QStringLiteral("Within half a grade: %1").arg(ModelSummary::percent(shipped_cv.AsDouble()))),
             qPrintable(window.detailsText()));
    QVERIFY(window.detailsText().contains(QStringLiteral("Confusion table")));
  }

  void badTrainingSetsSayWhyAndKeepTheActiveModel() {
    ModelsWindow window(*queue_, db_);
    window.selectScale(QStringLiteral("astm"));
    window.setWholeGradesOnly(true);
    const std::string before = ModelRegistry().ActivePath("astm");
    QSignalSpy refitted(&window, &ModelsWindow::refitFinished);

    // No ratings.
    window.addMeasurements({ids_[0], ids_[1], ids_[2], ids_[3]});
    QCOMPARE(window.trainingTable()->rowCount(), 4);
    QVERIFY(window.refit() != 0);
    QVERIFY(refitted.wait(20000));
    QCOMPARE(refitted.takeFirst().at(0).toBool(), false);
    QVERIFY2(window.statusText().contains(QStringLiteral("no rating")), qPrintable(window.statusText()));
    QVERIFY(!window.activateButton()->isEnabled());

    // One grade only (every specimen rated 4).
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < kObserverCount; ++k) QVERIFY(window.setRating(r, k, QStringLiteral("4")));
    }
    QVERIFY(window.refit() != 0);
    QVERIFY(refitted.wait(20000));
    QCOMPARE(refitted.takeFirst().at(0).toBool(), false);
    QVERIFY2(window.statusText().contains(QStringLiteral("two grades")), qPrintable(window.statusText()));

    // Fewer specimens than folds.
    window.removeRows({0, 1});
    QCOMPARE(window.trainingSet().rows.size(), std::size_t{2});
    QVERIFY(window.refit() != 0);
    QVERIFY(refitted.wait(20000));
    QCOMPARE(refitted.takeFirst().at(0).toBool(), false);
    QVERIFY2(window.statusText().contains(QStringLiteral("fewer than the 3 cross-validation folds")),
             qPrintable(window.statusText()));

    // A rating that is no grade of the scale is refused.
    QVERIFY(!window.setRating(0, 0, QStringLiteral("7")));
    QCOMPARE(ModelRegistry().ActivePath("astm"), before);
    QCOMPARE(window.activateCandidate(), JobId{0});
  }

  void refitsAndActivatesSmoothness() {
    ModelsWindow window(*queue_, db_);
    window.selectScale(QStringLiteral("tm124"));
    const std::string shipped = ModelRegistry().ActivePath("tm124");
    std::vector<std::int64_t> chosen(ids_.begin(), ids_.begin() + 6);
    window.addMeasurements(chosen);
    QCOMPARE(window.trainingTable()->rowCount(), 6);
    // Three observers; the label is their mean.
    const char* ratings[6][3] = {{"5", "5", "4"}, {"5", "4", "5"}, {"4", "4", "3.5"},
                                 {"4", "3.5", "4"}, {"3.5", "3", "3"}, {"3", "3", "3.5"}};
    for (int r = 0; r < 6; ++r) {
      for (int k = 0; k < 3; ++k) QVERIFY(window.setRating(r, k, QString::fromLatin1(ratings[r][k])));
    }
    QCOMPARE(window.trainingTable()->item(0, kObserverCount + 2)->text(), QStringLiteral("4.7"));

    QSignalSpy refitted(&window, &ModelsWindow::refitFinished);
    QVERIFY(window.refit() != 0);
    QVERIFY(refitted.wait(20000));
    QVERIFY2(refitted.takeFirst().at(0).toBool(), qPrintable(window.statusText()));

    // The same numbers as the core fitter on the same rows.
    const RefitSettings settings = window.refitSettings();
    const SmoothnessModel expected =
        FitSmoothnessModel(SmoothnessTrainingRows(window.trainingSet(), settings.features), settings.features, "x", "x");
    QVERIFY(window.candidate());
    QCOMPARE(window.candidate()->smoothness.fit.loo_rmse, expected.fit.loo_rmse);
    QCOMPARE(window.candidate()->smoothness.fit.r2, expected.fit.r2);
    const QString text = window.candidateText();
    QVERIFY2(text.contains(QStringLiteral("Leave-one-out RMSE: %1 grades").arg(ModelSummary::grades(expected.fit.loo_rmse))),
             qPrintable(text));
    QVERIFY2(text.contains(QString::number(expected.fit.r2, 'f', 3)), qPrintable(text));
    // Shown, not active yet.
    QCOMPARE(ModelRegistry().ActivePath("tm124"), shipped);

    QSignalSpy activated(&window, &ModelsWindow::activationFinished);
    QVERIFY(window.activateCandidate() != 0);
    QVERIFY(activated.wait(20000));
    QVERIFY2(activated.takeFirst().at(0).toBool(), qPrintable(window.statusText()));
    const std::string active = ModelRegistry().ActivePath("tm124");
    QCOMPARE(QString::fromStdString(fs::path(active).filename().string()), QStringLiteral("smoothness_tm124_v2.json"));
    QVERIFY(fs::path(active).parent_path() == fs::path(DefaultUserModelsDir()));
    QVERIFY(fs::exists(shipped));
    const SmoothnessModel written = ReadSmoothnessModel(active);
    QCOMPARE(written.name, std::string("smoothness_tm124_v2"));
    QCOMPARE(written.training_set.size(), std::size_t{6});
    QVERIFY(std::abs(written.fit.loo_rmse - expected.fit.loo_rmse) < 1e-8);  // JSON keeps 10 digits
    QVERIFY(!written.created.empty());
    const Json file = Json::ReadFile(active);
    QCOMPARE(file.Find("provenance")->Find("training_rows")->AsArray().size(), std::size_t{6});
    QVERIFY(!file.Find("provenance")->GetString("user", "").empty());
    QCOMPARE(file.Find("provenance")->Find("version")->AsInt(), 2);
    // New grades use it; the store knows it.
    QCOMPARE(GradeModels::Load(GradeOptions{}).smoothness_path, active);
    {
      auto store = ResultsStore::Open(db_.toStdString(), SqliteDb::Mode::kReadOnly);
      const auto record = store->ActiveModel("smoothness");
      QVERIFY(record.has_value());
      QCOMPARE(record->id, std::string("smoothness_tm124_v2"));
      QCOMPARE(record->version, std::string("2"));
    }
    QCOMPARE(window.installedTable()->rowCount(), 2);
    QCOMPARE(window.installedTable()->item(1, 1)->text(), QStringLiteral("active"));

    // The old one can be activated again; the new file stays.
    QVERIFY(window.activateInstalled(0) != 0);
    QVERIFY(activated.wait(20000));
    QVERIFY(activated.takeFirst().at(0).toBool());
    QVERIFY(fs::equivalent(ModelRegistry().ActivePath("tm124"), shipped));
    QVERIFY(fs::exists(active));
    QCOMPARE(window.installedTable()->item(0, 1)->text(), QStringLiteral("active"));
  }

  void retrainsAndActivatesPilling() {
    ModelsWindow window(*queue_, db_);
    window.selectScale(QStringLiteral("astm"));
    window.setWholeGradesOnly(true);
    window.setCrossValidation(3, 10);
    const std::string shipped = ModelRegistry().ActivePath("astm");
    window.addMeasurements(ids_);
    QCOMPARE(window.trainingTable()->rowCount(), 15);
    for (int r = 0; r < 15; ++r) {
      const QString grade = QString::number(kWholeGrades[r / 3]);
      // Observers disagree by half a grade now and then; the mean rounds back to the grade.
      QVERIFY(window.setRating(r, 0, grade));
      QVERIFY(window.setRating(r, 1, grade));
      QVERIFY(window.setRating(r, 2, r % 2 && kWholeGrades[r / 3] < 5 ? QString::number(kWholeGrades[r / 3] + 0.5) : grade));
    }

    QSignalSpy refitted(&window, &ModelsWindow::refitFinished);
    QVERIFY(window.refit() != 0);
    QVERIFY(refitted.wait(120000));
    QVERIFY2(refitted.takeFirst().at(0).toBool(), qPrintable(window.statusText()));

    const RefitSettings settings = window.refitSettings();
    QCOMPARE(settings.cv.folds, 3);
    QCOMPARE(settings.cv.repeats, 10);
    const FeatureTable table = PillingTrainingTable(window.trainingSet(), settings.cv.folds);
    const CrossValidationReport expected = EvaluateRepeatedCrossValidation(table, settings.train, settings.cv);
    QVERIFY(window.candidate());
    QCOMPARE(window.candidate()->cross_validation.accuracy, expected.accuracy);
    QCOMPARE(window.candidate()->cross_validation.within_half_grade, expected.within_half_grade);
    QVERIFY(window.candidate()->cross_validation.confusion == expected.confusion);
    const QString text = window.candidateText();
    QVERIFY2(text.contains(QStringLiteral("Cross-validated accuracy: %1").arg(ModelSummary::percent(expected.accuracy))),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Within half a grade: %1").arg(ModelSummary::percent(expected.within_half_grade))),
             qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("Confusion table")));
    QCOMPARE(expected.predictions, 150LL);
    QCOMPARE(ModelRegistry().ActivePath("astm"), shipped);

    QSignalSpy activated(&window, &ModelsWindow::activationFinished);
    QVERIFY(window.activateCandidate() != 0);
    QVERIFY(activated.wait(20000));
    QVERIFY2(activated.takeFirst().at(0).toBool(), qPrintable(window.statusText()));
    const std::string active = ModelRegistry().ActivePath("astm");
    QCOMPARE(QString::fromStdString(fs::path(active).filename().string()), QStringLiteral("pilling_astm_v2.json"));
    QVERIFY(fs::exists(shipped));
    const GradeModel written = GradeModel::Load(active);
    QCOMPARE(written.classes().size(), std::size_t{5});
    QCOMPARE(written.provenance().Find("training_rows")->AsArray().size(), std::size_t{15});
    QVERIFY(!written.provenance().GetString("user", "").empty());
    QCOMPARE(written.provenance().Find("version")->AsInt(), 2);
    QVERIFY(std::abs(written.cross_validation().Find("accuracy")->AsDouble() - expected.accuracy) < 1e-8);
    QCOMPARE(GradeModels::Load(GradeOptions{}).pilling_path, active);
    {
      auto store = ResultsStore::Open(db_.toStdString(), SqliteDb::Mode::kReadOnly);
      QCOMPARE(store->ActiveModel("pilling")->id, std::string("pilling_astm_v2"));
    }
    QCOMPARE(window.installedTable()->rowCount(), 2);
    QVERIFY(window.detailsText().contains(ModelSummary::percent(expected.accuracy)));
  }

  void toolsMenuOpensTheWindow() {
    QTemporaryDir settings_dir;
    QSettings settings(settings_dir.filePath(QStringLiteral("fabricqa.conf")), QSettings::IniFormat);
    settings.setValue(QStringLiteral("general/language"), QStringLiteral("en"));
    settings.setValue(QStringLiteral("capture/db_path"), db_);
    LanguageManager languages;
    MainWindow main(*queue_, settings, languages);
    auto* tools = main.findChild<QMenu*>(QStringLiteral("toolsMenu"));
    QVERIFY(tools);
    QAction* action = nullptr;
    for (QAction* a : tools->actions()) {
      if (a->objectName() == QLatin1String("gradeModelsAction")) action = a;
    }
    QVERIFY(action);
    QCOMPARE(action->text(), QStringLiteral("&Grade Models..."));
    action->trigger();
    auto* window = main.findChild<ModelsWindow*>(QStringLiteral("gradeModelsWindow"));
    QVERIFY(window);
    QVERIFY(window->isVisible());
    window->selectScale(QStringLiteral("astm"));
    // What the previous test activated is listed as the active version.
    QCOMPARE(window->installedTable()->rowCount(), 2);
    QCOMPARE(window->installedTable()->item(1, 0)->text(), QStringLiteral("2"));
    QCOMPARE(window->installedTable()->item(1, 1)->text(), QStringLiteral("active"));
  }

  void cleanupTestCase() { queue_.reset(); }

 private:
  QTemporaryDir dir_;
  QString db_;
  std::vector<std::int64_t> ids_;
  std::unique_ptr<JobQueue> queue_;
};

FABRICQA_QTEST_MAIN(TestModels)
#include "test_models.moc"
