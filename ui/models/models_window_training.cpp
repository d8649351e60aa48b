// ModelsWindow's training set: the table of specimens, ratings and features, and where its rows
// come from (the results database, a CSV, the active model's own table).
#include <cmath>
#include <filesystem>

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/common/error.h"
#include "core/store/results_store.h"
#include "ui/models/models_window.h"
#include "ui/models/models_window_columns.h"

namespace fabricqa::ui {

using namespace models_window;

void ModelsWindow::rebuildTrainingTable() {
  filling_table_ = true;
  const std::string key = set_.scale;
  training_table_->clear();
  training_table_->setColumnCount(kFirstFeatureColumn + static_cast<int>(set_.feature_names.size()));
  QStringList headers = {tr("Specimen"), tr("Source")};
  for (int k = 0; k < kObserverCount; ++k) headers << tr("Observer %1").arg(k + 1);
  headers << (IsSmoothnessScale(key) ? tr("Mean rating") : tr("Grade"));
  for (const auto& f : set_.feature_names) headers << Q(f);
  training_table_->setHorizontalHeaderLabels(headers);
  training_table_->setRowCount(static_cast<int>(set_.rows.size()));
  for (int r = 0; r < static_cast<int>(set_.rows.size()); ++r) {
    const TrainingRow& row = set_.rows[static_cast<std::size_t>(r)];
    training_table_->setItem(r, kSpecimenColumn, ReadOnlyItem(Q(row.specimen)));
    training_table_->setItem(r, kSourceColumn, ReadOnlyItem(Q(row.source)));
    for (int k = 0; k < kObserverCount; ++k) {
      training_table_->setItem(r, kFirstRatingColumn + k,
                               new QTableWidgetItem(Q(FormatRating(key, row.ratings[static_cast<std::size_t>(k)]))));
    }
    const double label = RowLabel(key, row);
    training_table_->setItem(r, kLabelColumn,
                             ReadOnlyItem(std::isfinite(label) ? Q(FormatRating(key, label)) : tr("(no rating)")));
    for (int f = 0; f < static_cast<int>(set_.feature_names.size()); ++f) {
      const auto it = row.features.find(set_.feature_names[static_cast<std::size_t>(f)]);
      const bool known = it != row.features.end() && std::isfinite(it->second);
      training_table_->setItem(r, kFirstFeatureColumn + f,
                               ReadOnlyItem(known ? QString::number(it->second, 'g', 4) : tr("(missing)")));
    }
  }
  training_table_->resizeColumnsToContents();
  filling_table_ = false;
}

void ModelsWindow::onTrainingCellChanged(int row, int column) {
  if (filling_table_ || column < kFirstRatingColumn || column >= kLabelColumn) return;
  if (row < 0 || row >= static_cast<int>(set_.rows.size())) return;
  TrainingRow& r = set_.rows[static_cast<std::size_t>(row)];
  double& rating = r.ratings[static_cast<std::size_t>(column - kFirstRatingColumn)];
  const QString text = training_table_->item(row, column)->text().trimmed();
  if (text.isEmpty()) {
    rating = std::numeric_limits<double>::quiet_NaN();
  } else {
    try {
      rating = ParseRating(set_.scale, text.toStdString());
      setStatus(QString(), false);
    } catch (const Error& e) {
      setStatus(Q(e.what()), true);
    }
  }
  clearCandidate();
  // Only this row's cells: the edited item must survive its own cellChanged signal.
  filling_table_ = true;
  training_table_->item(row, column)->setText(Q(FormatRating(set_.scale, rating)));
  const double label = RowLabel(set_.scale, r);
  training_table_->item(row, kLabelColumn)
      ->setText(std::isfinite(label) ? Q(FormatRating(set_.scale, label)) : tr("(no rating)"));
  filling_table_ = false;
}

bool ModelsWindow::setRating(int row, int observer, const QString& text) {
  if (row < 0 || row >= training_table_->rowCount() || observer < 0 || observer >= kObserverCount) return false;
  training_table_->item(row, kFirstRatingColumn + observer)->setText(text);
  const double stored = set_.rows[static_cast<std::size_t>(row)].ratings[static_cast<std::size_t>(observer)];
  return text.trimmed().isEmpty() ? true : std::isfinite(stored) && statusText().isEmpty();
}

bool ModelsWindow::loadStoredMeasurements(std::vector<ResultRow>& rows) {
  rows.clear();
  if (db_path_.isEmpty() || !QFileInfo::exists(db_path_)) {
    setStatus(tr("There is no results database yet: grade specimens first, or import a feature CSV."), true);
    return false;
  }
  try {
    auto store = ResultsStore::Open(db_path_.toStdString(), SqliteDb::Mode::kReadOnly);
    rows = store->Query(ResultQuery{});
  } catch (const Error& e) {
    setStatus(tr("The results database cannot be read: %1").arg(Q(e.what())), true);
    return false;
  }
  return true;
}

void ModelsWindow::addMeasurements(const std::vector<std::int64_t>& measurement_ids) {
  std::vector<ResultRow> stored;
  if (!loadStoredMeasurements(stored)) return;
  int added = 0, duplicates = 0;
  for (std::int64_t id : measurement_ids) {
    const auto it = std::find_if(stored.begin(), stored.end(), [&](const ResultRow& r) { return r.measurement.id == id; });
    if (it == stored.end()) continue;
    if (std::any_of(set_.rows.begin(), set_.rows.end(), [&](const TrainingRow& r) { return r.measurement_id == id; })) {
      ++duplicates;
      continue;
    }
    set_.rows.push_back(RowFromResult(*it, set_.scale, set_.feature_names));
    ++added;
  }
  clearCandidate();
  rebuildTrainingTable();
  setStatus(duplicates ? tr("%n specimen(s) added; %1 already in the set.", nullptr, added).arg(duplicates)
                       : tr("%n specimen(s) added: enter the three observers' ratings.", nullptr, added),
            false);
}

bool ModelsWindow::importCsv(const QString& path) {
  try {
    std::vector<TrainingRow> rows = ReadTrainingCsv(path.toStdString(), set_.scale, set_.feature_names);
    const int n = static_cast<int>(rows.size());
    for (auto& r : rows) set_.rows.push_back(std::move(r));
    clearCandidate();
    rebuildTrainingTable();
    setStatus(tr("%n row(s) imported from %1.", nullptr, n).arg(QFileInfo(path).fileName()), false);
    return true;
  } catch (const Error& e) {
    setStatus(tr("Cannot import %1: %2").arg(path, Q(e.what())), true);
    return false;
  }
}

void ModelsWindow::removeRows(const std::vector<int>& rows) {
  std::set<int> unique(rows.begin(), rows.end());
  for (auto it = unique.rbegin(); it != unique.rend(); ++it) {
    if (*it >= 0 && *it < static_cast<int>(set_.rows.size())) set_.rows.erase(set_.rows.begin() + *it);
  }
  clearCandidate();
  rebuildTrainingTable();
}

void ModelsWindow::loadActiveTrainingSet() {
  try {
    const std::string active = registry_.ActivePath(set_.scale);
    if (IsSmoothnessScale(set_.scale)) {
      const SmoothnessModel m = ReadSmoothnessModel(active);
      for (const SmoothnessSpecimen& s : m.training_set) {
        TrainingRow row;
        row.specimen = s.id;
        row.source = std::filesystem::path(active).filename().string();
        for (const auto& f : set_.feature_names) row.features[f] = SmoothnessFeatureValue(s.features, f);
        for (std::size_t k = 0; k < s.ratings.size() && k < row.ratings.size(); ++k) row.ratings[k] = s.ratings[k];
        set_.rows.push_back(std::move(row));
      }
      clearCandidate();
      rebuildTrainingTable();
      setStatus(tr("%n specimen(s) of the active model added.", nullptr, static_cast<int>(m.training_set.size())), false);
      return;
    }
    // Classifier files keep where their table came from; relative to the program's folder.
    const GradeModel m = GradeModel::Load(active);
    std::filesystem::path source = m.provenance().GetString("source", "");
    if (source.is_relative()) {
      const auto shipped = std::filesystem::path(registry_.shipped_models_dir()).parent_path().parent_path() / source;
      if (std::filesystem::exists(shipped)) source = shipped;
    }
    if (source.empty() || !std::filesystem::exists(source)) {
      setStatus(tr("The active model's feature table '%1' is not available; import a CSV instead.").arg(Q(source.string())),
                true);
      return;
    }
    importCsv(Q(source.string()));
  } catch (const Error& e) {
    setStatus(Q(e.what()), true);
  }
}

void ModelsWindow::pickFromHistory() {
  std::vector<ResultRow> stored;
  if (!loadStoredMeasurements(stored)) return;
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Add measured specimens"));
  auto* layout = new QVBoxLayout(&dialog);
  auto* table = new QTableWidget(static_cast<int>(stored.size()), 4, &dialog);
  table->setHorizontalHeaderLabels({tr("Specimen"), tr("Lot"), tr("Measured"), tr("Method")});
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int r = 0; r < static_cast<int>(stored.size()); ++r) {
    const ResultRow& row = stored[static_cast<std::size_t>(r)];
    table->setItem(r, 0, new QTableWidgetItem(Q(row.specimen.code)));
    table->setItem(r, 1, new QTableWidgetItem(Q(row.specimen.lot)));
    table->setItem(r, 2, new QTableWidgetItem(Q(row.measurement.created_utc)));
    table->setItem(r, 3, new QTableWidgetItem(Q(row.specimen.test_method)));
  }
  table->resizeColumnsToContents();
  layout->addWidget(new QLabel(tr("Select the specimens that observers rated:"), &dialog));
  layout->addWidget(table, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(buttons);
  dialog.resize(640, 480);
  if (dialog.exec() != QDialog::Accepted) return;
  std::vector<std::int64_t> ids;
  for (const QModelIndex& i : table->selectionModel()->selectedRows()) {
    ids.push_back(stored[static_cast<std::size_t>(i.row())].measurement.id);
  }
  addMeasurements(ids);
}

void ModelsWindow::chooseCsv() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import rated specimens"), QString(),
                                                    tr("Feature tables (*.csv);;All files (*)"));
  if (!path.isEmpty()) importCsv(path);
}

}  // namespace fabricqa::ui
