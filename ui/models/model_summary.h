#pragma once
// Fit statistics as the Grade models window shows them: for a TM124 model R^2 (combined and per
// feature) and the leave-one-out error; for a pilling / fuzzing classifier the repeated
// cross-validation's accuracy, accuracy within half a grade and the confusion table. The same
// text for an installed model and for a refitted candidate, from the same JSON the core writes.
#include <QCoreApplication>
#include <QString>

#include "core/common/json.h"

namespace fabricqa::ui {

class ModelSummary {
  Q_DECLARE_TR_FUNCTIONS(ModelSummary)

 public:
  // `fit`: SmoothnessFitJson (TM124) or CrossValidationReport::ToJson (pilling scales).
  static QString fitText(const QString& scale, const Json& fit);
  // One line for the installed-models table.
  static QString fitShort(const QString& scale, const Json& fit);
  // Percent with one decimal ("97.8 %") and grades with two ("0.31"): what the texts use.
  static QString percent(double fraction);
  static QString grades(double value);
};

}  // namespace fabricqa::ui
