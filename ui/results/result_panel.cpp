#include "ui/results/result_panel.h"

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QMessageBox>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <filesystem>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/pipeline/grade_specimen.h"
#include "core/report/csv_report.h"
#include "core/report/result_fields.h"
#include "core/store/results_store.h"
#include "core/wrinkle/smoothness_model.h"
#include "ui/results/override_dialog.h"
#ifdef FABRICQA_HAVE_SURFACE_VIEWER
#include <QDialog>

#include "core/surface/height_map.h"
#include "ui/viewer/surface_viewer.h"
#endif

namespace fabricqa::ui {
namespace {

// An image that fits its label, keeping the aspect ratio, rescaled when the label is resized.
class FittedImage : public QLabel {
 public:
  FittedImage(const QString& path, QWidget* parent) : QLabel(parent), image_(path) {
    setAlignment(Qt::AlignCenter);
    setMinimumSize(200, 140);
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    if (image_.isNull()) setText(QObject::tr("cannot read %1").arg(path));
  }

 protected:
  void resizeEvent(QResizeEvent* event) override {
    QLabel::resizeEvent(event);
    if (!image_.isNull()) {
      setPixmap(QPixmap::fromImage(image_.scaled(event->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
    }
  }

 private:
  QImage image_;
};

QChartView* HistogramChart(const QString& title, const Json& histogram) {
  auto* series = new QLineSeries;
  const Json* edges = histogram.Find("edges");
  const Json* counts = histogram.Find("counts");
  double peak = 1;
  if (edges && counts && edges->is_array() && counts->is_array() && edges->size() == counts->size() + 1) {
    // Drawn as steps: each bin is a flat segment from its lower to its upper edge.
    series->append((*edges)[0].AsDouble(), 0);
    for (std::size_t i = 0; i < counts->size(); ++i) {
      const double c = (*counts)[i].AsDouble();
      peak = std::max(peak, c);
      series->append((*edges)[i].AsDouble(), c);
      series->append((*edges)[i + 1].AsDouble(), c);
    }
    series->append((*edges)[edges->size() - 1].AsDouble(), 0);
  }
  auto* chart = new QChart;
  chart->addSeries(series);
  chart->setTitle(title);
  chart->legend()->hide();
  auto* x = new QValueAxis;
  auto* y = new QValueAxis;
  y->setRange(0, peak * 1.1);
  y->setLabelFormat(QStringLiteral("%d"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  auto* view = new QChartView(chart);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(180);
  return view;
}

bool IsSmoothness(const std::string& standard) { return standard == kSmoothnessStandard; }

}  // namespace

QString FormatGrade(const std::string& standard, double value) {
  if (IsFuzzingStandard(standard)) return QString::fromStdString(FuzzingGradeText(value));
  const QString number = QString::number(value, 'f', std::abs(value - std::round(value)) < 1e-9 ? 0 : 1);
  return IsSmoothness(standard) ? QStringLiteral("SA-") + number : number;
}

ResultPanel::ResultPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("resultPanel"));
  title_ = new QLabel(this);
  QFont big = title_->font();
  big.setPointSizeF(big.pointSizeF() * 1.5);
  big.setBold(true);
  title_->setFont(big);
  details_ = new QLabel(this);
  details_->setWordWrap(true);
  details_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  test_grade_ = new QLabel(this);
  test_grade_->setObjectName(QStringLiteral("testGrade"));
  test_grade_->setWordWrap(true);
  test_grade_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("resultMessage"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  grades_ = new QWidget(this);
  grades_layout_ = new QVBoxLayout(grades_);
  grades_layout_->setContentsMargins(0, 0, 0, 0);
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("resultTabs"));
  features_ = new QTableWidget(this);
  features_->setObjectName(QStringLiteral("featuresTable"));
  features_->setColumnCount(2);
  features_->horizontalHeader()->setStretchLastSection(true);
  features_->verticalHeader()->hide();
  features_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  pdf_button_ = new QPushButton(this);
  pdf_button_->setObjectName(QStringLiteral("exportPdfButton"));
  csv_button_ = new QPushButton(this);
  csv_button_->setObjectName(QStringLiteral("exportCsvButton"));
  connect(pdf_button_, &QPushButton::clicked, this, [this] { askExport(true); });
  connect(csv_button_, &QPushButton::clicked, this, [this] { askExport(false); });
#ifdef FABRICQA_HAVE_SURFACE_VIEWER
  view3d_button_ = new QPushButton(this);
  view3d_button_->setObjectName(QStringLiteral("open3dButton"));
  connect(view3d_button_, &QPushButton::clicked, this, &ResultPanel::open3d);
#endif

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(pdf_button_);
  buttons->addWidget(csv_button_);
  if (view3d_button_) buttons->addWidget(view3d_button_);
  buttons->addStretch(1);
  auto* left = new QVBoxLayout;
  left->addWidget(title_);
  left->addWidget(details_);
  left->addWidget(message_);
  left->addWidget(grades_);
  left->addWidget(test_grade_);
  left->addLayout(buttons);
  left->addWidget(features_, 1);
  auto* left_widget = new QWidget(this);
  left_widget->setLayout(left);
  left_widget->setMinimumWidth(400);
  left_widget->setMaximumWidth(520);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(left_widget);
  layout->addWidget(tabs_, 1);
  retranslateUi();
  rebuild();
}

bool ResultPanel::showSpecimen(const QString& db_path, const QString& code) {
  try {
    auto store = ResultsStore::Open(db_path.toStdString(), SqliteDb::Mode::kReadOnly);
    ResultQuery query;
    query.specimen_code = code.toStdString();
    const auto rows = store->Query(query);
    for (const auto& r : rows) {
      if (r.specimen.code == query.specimen_code) {
        showRow(r, db_path);
        return true;
      }
    }
    showFailure(code, tr("No stored result for specimen %1 in %2.").arg(code, db_path));
  } catch (const Error& e) {
    showFailure(code, QString::fromUtf8(e.what()));
  }
  return false;
}

void ResultPanel::showRow(const ResultRow& row, const QString& db_path) {
  row_ = row;
  db_path_ = db_path;
  try {
    result_ = ParseStoredResult(row);
  } catch (const Error& e) {
    result_ = Json::MakeObject();
    FQA_LOG_WARNING << "stored result of " << row.specimen.code << " is unreadable: " << e.what();
  }
  message_->clear();
  message_->setStyleSheet(QString());
  loadTest();
  rebuild();
  emit rowChanged();
}

void ResultPanel::loadTest() {
  test_rows_.clear();
  if (!row_ || row_->test_code.empty()) return;
  try {
    auto store = ResultsStore::Open(db_path_.toStdString(), SqliteDb::Mode::kReadOnly);
    const auto test = store->GetTest(row_->test_code);
    ResultQuery query;
    query.test_code = row_->test_code;
    auto rows = store->Query(query);
    // One row per specimen (its newest capture), in the test's order.
    for (const std::int64_t id : test ? test->specimen_ids : std::vector<std::int64_t>{}) {
      const ResultRow* newest = nullptr;
      for (const ResultRow& r : rows) {
        if (r.specimen.id == id) newest = &r;
      }
      if (newest) test_rows_.push_back(*newest);
    }
  } catch (const Error& e) {
    FQA_LOG_WARNING << "test " << row_->test_code << " cannot be read: " << e.what();
  }
}

QString ResultPanel::testGradeText() const { return test_grade_->text(); }

void ResultPanel::showFailure(const QString& code, const QString& message) {
  row_.reset();
  result_ = Json::MakeObject();
  rebuild();
  title_->setText(tr("Specimen %1").arg(code));
  message_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
  message_->setText(message);
  emit rowChanged();
}

QString ResultPanel::gradeText(const QString& standard) const {
  const auto it = grade_labels_.find(standard);
  return it == grade_labels_.end() ? QString() : it->second->text();
}

QString ResultPanel::message() const { return message_->text(); }

void ResultPanel::rebuild() {
  grade_labels_.clear();
  while (QLayoutItem* item = grades_layout_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  while (tabs_->count() > 0) {
    QWidget* page = tabs_->widget(0);
    tabs_->removeTab(0);
    delete page;
  }
  features_->setRowCount(0);
  test_grade_->clear();
  test_grade_->setVisible(false);
  pdf_button_->setEnabled(row_.has_value());
  csv_button_->setEnabled(row_.has_value());
  if (view3d_button_) view3d_button_->setEnabled(!heightMapPath().isEmpty());
  if (!row_) {
    title_->setText(tr("No result yet"));
    details_->setText(tr("Capture & Grade a specimen or open one from the history."));
    return;
  }
  const ResultRow& r = *row_;
  const SpecimenRecord& s = r.specimen;
  title_->setText(tr("Specimen %1").arg(QString::fromStdString(s.code)));
  // Only what was entered: a lab that records no lot or cycles gets no empty labels.
  QStringList line1, line2;
  auto part = [](QStringList& list, const QString& format, const std::string& value) {
    if (!value.empty()) list << format.arg(QString::fromStdString(value).toHtmlEscaped());
  };
  part(line1, tr("lot %1"), s.lot);
  part(line1, QStringLiteral("%1"), s.description);
  part(line1, QStringLiteral("%1"), s.test_method);
  part(line1, tr("%1 cycles"), s.cycles);
  part(line2, tr("captured %1"), r.capture.captured_utc);
  part(line2, tr("operator %1"), s.operator_name);
  if (!r.capture.complete) line2 << tr("<b>incomplete pair</b>");
  details_->setText(line1.join(QStringLiteral(" · ")) + QStringLiteral("<br>") + line2.join(QStringLiteral(" · ")));

  // What result.json warns about the grades (a height map too coarse for the fabric, ...) above
  // the grade cards, where it cannot be missed.
  if (const std::vector<std::string> warnings = ResultWarnings(result_); !warnings.empty()) {
    QStringList lines;
    for (const std::string& w : warnings) lines << QString::fromStdString(w).toHtmlEscaped();
    auto* warning = new QLabel(tr("<b>Warning:</b> %1").arg(lines.join(QStringLiteral("<br>"))), grades_);
    warning->setObjectName(QStringLiteral("gradeWarning"));
    warning->setWordWrap(true);
    warning->setTextInteractionFlags(Qt::TextSelectableByMouse);
    warning->setStyleSheet(QStringLiteral("background: #fff4ce; color: #5c4400; border: 2px solid #c77700; padding: 6px;"));
    grades_layout_->addWidget(warning);
  }

  // One card per grade; `model_id` empty: a grade read from result.json, which cannot be overridden.
  auto add_card = [&](const std::string& standard_name, const GradeView& view, const std::string& model_id) {
    const QString standard = QString::fromStdString(standard_name);
    auto* card = new QFrame(grades_);
    card->setFrameShape(QFrame::StyledPanel);
    const bool is_method = standard_name == s.test_method;
    card->setStyleSheet(is_method ? QStringLiteral("QFrame { background: #eef5ff; }") : QString());
    // The fuzzing scale's name says what it grades.
    auto* name = new QLabel(IsSmoothness(standard_name)       ? tr("%1 smoothness").arg(standard)
                            : IsFuzzingStandard(standard_name) ? standard
                                                               : tr("%1 pilling").arg(standard),
                            card);
    auto* value = new QLabel(FormatGrade(standard_name, view.effective), card);
    value->setObjectName(QStringLiteral("gradeValue"));
    QFont huge = value->font();
    huge.setPointSizeF(huge.pointSizeF() * 2.6);
    huge.setBold(true);
    value->setFont(huge);
    grade_labels_[standard] = value;
    QStringList notes;
    if (view.score) {
      notes << (IsSmoothness(standard_name) ? tr("continuous score %1").arg(*view.score, 0, 'f', 2)
                                            : tr("confidence %1").arg(*view.score, 0, 'f', 2));
    }
    if (view.effective != view.measured || !view.override_reason.empty()) {
      notes << tr("overridden by %1 (measured %2): %3")
                   .arg(QString::fromStdString(view.override_who), FormatGrade(standard_name, view.measured),
                        QString::fromStdString(view.override_reason));
    }
    if (!model_id.empty()) notes << tr("model %1").arg(QString::fromStdString(model_id));
    auto* note = new QLabel(notes.join(QStringLiteral("<br>")), card);
    note->setWordWrap(true);
    auto* grid = new QGridLayout(card);
    grid->addWidget(name, 0, 0, 1, 2);
    grid->addWidget(value, 1, 0, 2, 1);
    grid->addWidget(note, 1, 1);
    if (!model_id.empty()) {
      auto* override_button = new QPushButton(tr("Override..."), card);
      override_button->setObjectName(QStringLiteral("overrideButton"));
      connect(override_button, &QPushButton::clicked, this, [this, standard] { askOverride(standard); });
      grid->addWidget(override_button, 2, 1, Qt::AlignRight);
    }
    grid->setColumnStretch(1, 1);
    grades_layout_->addWidget(card);
  };
  bool fuzzing_stored = false;
  for (const GradeRecord& g : r.measurement.grades) {
    const GradeView view = GradeOf(r, g.standard);
    if (!view.present) continue;
    fuzzing_stored = fuzzing_stored || IsFuzzingStandard(g.standard);
    add_card(g.standard, view, g.model_id);
  }
  // A result stored before the fuzzing grade had its own record still shows the grade it computed.
  if (const GradeView fuzz = FuzzingGradeOf(r); fuzz.present && !fuzzing_stored) add_card(kFuzzingStandard, fuzz, {});

  if (r.measurement.regrade_of > 0) {
    auto* note = new QLabel(tr("Re-graded with the current model; the earlier result is kept in the history."), grades_);
    note->setObjectName(QStringLiteral("regradeNote"));
    note->setWordWrap(true);
    grades_layout_->addWidget(note);
  }
  if (!r.test_code.empty()) {
    QStringList parts;
    for (const TestGradeView& view : TestGradesOf(test_rows_)) {
      QStringList specimens;
      for (const auto& [code, grade] : view.specimens) {
        specimens << QStringLiteral("%1 %2").arg(QString::fromStdString(code), FormatGrade(view.standard, grade));
      }
      parts << tr("%1: <b>%2</b> (%3)")
                   .arg(QString::fromStdString(view.standard).toHtmlEscaped(),
                        std::isfinite(view.reported) ? FormatGrade(view.standard, view.reported) : QStringLiteral("-"),
                        specimens.join(QStringLiteral(", ")).toHtmlEscaped());
    }
    test_grade_->setText(tr("Test %1 (%2 of %3 specimens graded): %4")
                             .arg(QString::fromStdString(r.test_code).toHtmlEscaped())
                             .arg(static_cast<int>(test_rows_.size()))
                             .arg(static_cast<int>(kSpecimensPerTest))
                             .arg(parts.join(QStringLiteral("<br>"))));
    test_grade_->setVisible(true);
  }

  const auto features = FlatFeatures(result_);
  features_->setRowCount(static_cast<int>(features.size()));
  for (int i = 0; i < static_cast<int>(features.size()); ++i) {
    features_->setItem(i, 0, new QTableWidgetItem(QString::fromStdString(features[i].first)));
    auto* v = new QTableWidgetItem(QString::number(features[i].second, 'g', 5));
    v->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    features_->setItem(i, 1, v);
  }
  features_->resizeColumnToContents(0);

  // Images in the order an operator checks them: what the camera saw, then what was found.
  if (const Json* artifacts = result_.Find("artifacts"); artifacts && artifacts->is_object()) {
    const std::pair<const char*, QString> order[] = {{"photo", tr("Photo")},
                                                     {"wrinkle_map", tr("Wrinkle map")},
                                                     {"pill_map", tr("Pill map")},
                                                     {"range_map", tr("Range map")}};
    for (const auto& [key, label] : order) {
      if (const Json* path = artifacts->Find(key); path && path->is_string()) {
        tabs_->addTab(new FittedImage(QString::fromStdString(path->AsString()), tabs_), label);
      }
    }
  }
  if (const Json* histograms = result_.Find("histograms"); histograms && histograms->is_object()) {
    auto* page = new QWidget(tabs_);
    auto* column = new QVBoxLayout(page);
    const std::pair<const char*, QString> charts[] = {
        {"wrinkle_amplitude_mm", tr("Wrinkle amplitude (mm)")},
        {"wrinkle_sharpness", tr("Wrinkle sharpness")},
        {"pill_height_mm", tr("Pill height (mm)")}};
    for (const auto& [key, title] : charts) {
      if (const Json* h = histograms->Find(key)) column->addWidget(HistogramChart(title, *h));
    }
    tabs_->addTab(page, tr("Histograms"));
  }
}

bool ResultPanel::overrideGrade(const QString& standard, double value, const QString& who, const QString& reason,
                                QString* problem) {
  auto fail = [&](const QString& text) {
    if (problem) *problem = text;
    return false;
  };
  if (!row_) return fail(tr("No result is shown."));
  if (reason.trimmed().isEmpty()) return fail(tr("An override needs a reason."));
  const GradeRecord* grade = nullptr;
  for (const GradeRecord& g : row_->measurement.grades) {
    if (QString::fromStdString(g.standard) == standard) grade = &g;
  }
  if (!grade) return fail(tr("This result has no %1 grade.").arg(standard));
  const std::vector<double> grades = GradesOfStandard(standard.toStdString());
  if (!IsGradeOf(grades, value)) {
    return fail(tr("%1 is no grade of %2 (%3).").arg(value).arg(standard, GradeList(grades)));
  }
  try {
    {
      auto store = ResultsStore::Open(db_path_.toStdString());
      store->OverrideGrade(grade->id, value, who.trimmed().toStdString(), reason.trimmed().toStdString());
    }
    FQA_LOG_INFO << "grade " << standard.toStdString() << " of " << row_->specimen.code << " overridden to "
                 << value << " by " << who.toStdString() << ": " << reason.toStdString();
    const bool shown = showSpecimen(db_path_, QString::fromStdString(row_->specimen.code));
    emit gradeOverridden();
    return shown;
  } catch (const Error& e) {
    return fail(QString::fromUtf8(e.what()));
  }
}

void ResultPanel::askOverride(const QString& standard) {
  if (!row_) return;
  const GradeView view = GradeOf(*row_, standard.toStdString());
  const QString who = operator_name_.isEmpty() ? QString::fromStdString(row_->specimen.operator_name) : operator_name_;
  OverrideDialog dialog(standard, view.effective, GradesOfStandard(standard.toStdString()), who, this);
  if (dialog.exec() != QDialog::Accepted) return;
  QString problem;
  if (!overrideGrade(standard, dialog.grade(), dialog.who(), dialog.reason(), &problem)) {
    QMessageBox::warning(this, tr("Override not saved"), problem);
  }
}

bool ResultPanel::exportPdf(const QString& path, QString* problem) {
  if (!row_) return false;
  try {
    std::optional<ReportCalibration> calibration;
    if (!row_->capture.calibration_id.empty()) {
      auto store = ResultsStore::Open(db_path_.toStdString(), SqliteDb::Mode::kReadOnly);
      if (const auto c = store->GetCalibration(row_->capture.calibration_id)) {
        calibration = ReportCalibration{c->id, c->created_utc, c->rms_px};
      }
    }
    // A specimen of a triplicate test: the test's report (every specimen and the test grade).
    WriteSpecimenReport(path.toStdString(), test_rows_.size() > 1 ? test_rows_ : std::vector<ResultRow>{*row_},
                        calibration, report_);
    FQA_LOG_INFO << "report of " << row_->specimen.code << " written to " << path.toStdString();
    return true;
  } catch (const Error& e) {
    if (problem) *problem = QString::fromUtf8(e.what());
    return false;
  }
}

bool ResultPanel::exportCsv(const QString& path, QString* problem) {
  if (!row_) return false;
  try {
    WriteResultsCsv(path.toStdString(), test_rows_.size() > 1 ? test_rows_ : std::vector<ResultRow>{*row_});
    FQA_LOG_INFO << "CSV of " << row_->specimen.code << " written to " << path.toStdString();
    return true;
  } catch (const Error& e) {
    if (problem) *problem = QString::fromUtf8(e.what());
    return false;
  }
}

void ResultPanel::askExport(bool pdf) {
  if (!row_) return;
  const QString base = QString::fromStdString(row_->specimen.code) + (pdf ? QStringLiteral(".pdf") : QStringLiteral(".csv"));
  const QString path = QFileDialog::getSaveFileName(this, pdf ? tr("Export PDF report") : tr("Export CSV"), base,
                                                    pdf ? tr("PDF (*.pdf)") : tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString problem;
  const bool ok = pdf ? exportPdf(path, &problem) : exportCsv(path, &problem);
  if (!ok) QMessageBox::warning(this, tr("Export failed"), problem);
}

QString ResultPanel::heightMapPath() const {
  if (!row_) return {};
  // The images are written into <out>/images and the reconstruction into <out>.
  const Json* artifacts = result_.Find("artifacts");
  const Json* photo = artifacts ? artifacts->Find("photo") : nullptr;
  if (!photo || !photo->is_string()) return {};
  const std::filesystem::path out = std::filesystem::path(photo->AsString()).parent_path().parent_path();
  std::error_code ec;
  if (!std::filesystem::exists(out / "height.pfm", ec) || !std::filesystem::exists(out / "height.json", ec)) return {};
  return QString::fromStdString((out / "height.pfm").string());
}

QWidget* ResultPanel::open3d() {
#ifdef FABRICQA_HAVE_SURFACE_VIEWER
  const QString pfm = heightMapPath();
  if (pfm.isEmpty()) return nullptr;
  // The capture's output folder: height map, overlays.json, result.json and images/, read on
  // the viewer's loader thread (wrinkles, pills, reference plane, leveling, boundary, photo).
  const QString folder = QString::fromStdString(std::filesystem::path(pfm.toStdString()).parent_path().string());
  auto* dialog = new QDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(tr("Specimen %1 in 3D").arg(QString::fromStdString(row_->specimen.code)));
  auto* viewer = new SurfaceViewer(dialog);
  auto* layout = new QVBoxLayout(dialog);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(viewer);
  connect(viewer, &SurfaceViewer::loadFailed, dialog, [this, dialog](const QString& message) {
    dialog->close();
    QMessageBox::warning(this, tr("Cannot open in 3D"), message);
  });
  dialog->resize(1000, 720);
  dialog->show();
  viewer->openSpecimenFolder(folder);
  return viewer;
#else
  return nullptr;
#endif
}

void ResultPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    retranslateUi();
    if (row_) rebuild();
  }
  QWidget::changeEvent(event);
}

void ResultPanel::retranslateUi() {
  pdf_button_->setText(tr("Export PDF..."));
  csv_button_->setText(tr("Export CSV..."));
  if (view3d_button_) view3d_button_->setText(tr("Open in 3D..."));
  features_->setHorizontalHeaderLabels({tr("Feature"), tr("Value")});
}

}  // namespace fabricqa::ui
