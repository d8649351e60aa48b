#pragma once
// The training table's columns and small helpers shared by ModelsWindow's two source files
// (models_window.cpp, models_window_training.cpp). Private to ui/models.
#include <string>

#include <QString>
#include <QTableWidgetItem>

#include "ui/models/training_set.h"

namespace fabricqa::ui::models_window {

constexpr int kSpecimenColumn = 0;
constexpr int kSourceColumn = 1;
constexpr int kFirstRatingColumn = 2;
constexpr int kLabelColumn = kFirstRatingColumn + kObserverCount;
constexpr int kFirstFeatureColumn = kLabelColumn + 1;

inline QString Q(const std::string& s) { return QString::fromStdString(s); }

inline QTableWidgetItem* ReadOnlyItem(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

}  // namespace fabricqa::ui::models_window
