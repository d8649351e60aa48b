#include "ui/models/model_summary.h"

#include <QStringList>

namespace fabricqa::ui {
namespace {

double Number(const Json& j, const char* key, double fallback = 0) {
  const Json* v = j.Find(key);
  return v && v->is_number() ? v->AsDouble() : fallback;
}

bool IsSmoothness(const QString& scale) { return scale == QLatin1String("tm124"); }

}  // namespace

QString ModelSummary::percent(double fraction) { return QString::number(100.0 * fraction, 'f', 1) + QStringLiteral(" %"); }

QString ModelSummary::grades(double value) { return QString::number(value, 'f', 2); }

QString ModelSummary::fitShort(const QString& scale, const Json& fit) {
  if (!fit.is_object() || fit.AsObject().empty()) return tr("no fit statistics");
  if (IsSmoothness(scale)) {
    return tr("R² %1, LOO error %2 grades").arg(QString::number(Number(fit, "r2"), 'f', 3), grades(Number(fit, "loo_rmse_grades")));
  }
  return tr("CV accuracy %1, within half a grade %2")
      .arg(percent(Number(fit, "accuracy")), percent(Number(fit, "within_half_grade")));
}

QString ModelSummary::fitText(const QString& scale, const Json& fit) {
  if (!fit.is_object() || fit.AsObject().empty()) return tr("The model file has no fit statistics.");
  QStringList lines;
  if (IsSmoothness(scale)) {
    lines << tr("Rated specimens: %1").arg(static_cast<int>(Number(fit, "specimen_count")));
    lines << tr("R² (combined, training set): %1").arg(QString::number(Number(fit, "r2"), 'f', 3));
    if (const Json* per = fit.Find("r2_per_feature"); per && per->is_object()) {
      for (const auto& [name, value] : per->AsObject()) {
        if (value.is_number()) {
          lines << tr("R² %1 alone: %2").arg(QString::fromStdString(name), QString::number(value.AsDouble(), 'f', 3));
        }
      }
    }
    lines << tr("Fit RMSE: %1 grades").arg(grades(Number(fit, "rmse_grades")));
    lines << tr("Leave-one-out RMSE: %1 grades (largest error %2 grades)")
                 .arg(grades(Number(fit, "loo_rmse_grades")), grades(Number(fit, "loo_max_abs_error_grades")));
    return lines.join(QLatin1Char('\n'));
  }
  lines << QString::fromStdString(fit.GetString("method", ""));
  lines << tr("Specimens: %1, predictions: %2")
               .arg(static_cast<int>(Number(fit, "specimens")))
               .arg(static_cast<qlonglong>(Number(fit, "predictions")));
  lines << tr("Cross-validated accuracy: %1 (SD over repeats %2)")
               .arg(percent(Number(fit, "accuracy")), percent(Number(fit, "accuracy_sd_over_repeats")));
  lines << tr("Within half a grade: %1").arg(percent(Number(fit, "within_half_grade")));
  lines << tr("Within one grade: %1").arg(percent(Number(fit, "within_one_grade")));
  lines << tr("Mean absolute error: %1 grades").arg(grades(Number(fit, "mean_abs_error_grades")));
  QStringList labels;
  if (const Json* per = fit.Find("per_class"); per && per->is_array()) {
    for (const Json& c : per->AsArray()) labels << QString::fromStdString(c.GetString("grade", "?"));
  }
  const Json* confusion = fit.Find("confusion_true_by_predicted");
  if (confusion && confusion->is_array() && static_cast<int>(confusion->AsArray().size()) == labels.size()) {
    lines << QString() << tr("Confusion table (rows: visual grade, columns: predicted grade), summed over repeats:");
    QString header = QStringLiteral("%1").arg(QString(), 6);
    for (const QString& l : labels) header += QStringLiteral("%1").arg(l, 6);
    lines << header;
    for (int r = 0; r < labels.size(); ++r) {
      QString row = QStringLiteral("%1").arg(labels[r], 6);
      for (const Json& n : confusion->AsArray()[static_cast<std::size_t>(r)].AsArray()) {
        row += QStringLiteral("%1").arg(static_cast<qlonglong>(n.AsDouble()), 6);
      }
      lines << row;
    }
  }
  if (const Json* per = fit.Find("per_class"); per && per->is_array()) {
    lines << QString() << tr("Per grade (Table 5.2 layout):") << QStringLiteral("%1%2%3%4%5")
                                                                     .arg(QString(), 6)
                                                                     .arg(QStringLiteral("FP"), 7)
                                                                     .arg(QStringLiteral("FN"), 7)
                                                                     .arg(QStringLiteral("TP"), 7)
                                                                     .arg(QStringLiteral("TN"), 7);
    for (const Json& c : per->AsArray()) {
      lines << QStringLiteral("%1%2%3%4%5")
                   .arg(QString::fromStdString(c.GetString("grade", "?")), 6)
                   .arg(static_cast<qlonglong>(Number(c, "FP")), 7)
                   .arg(static_cast<qlonglong>(Number(c, "FN")), 7)
                   .arg(static_cast<qlonglong>(Number(c, "TP")), 7)
                   .arg(static_cast<qlonglong>(Number(c, "TN")), 7);
    }
  }
  if (const Json* mis = fit.Find("misclassified"); mis && mis->is_array() && !mis->AsArray().empty()) {
    lines << QString() << tr("Misclassified:");
    for (const Json& m : mis->AsArray()) {
      if (m.is_string()) lines << QStringLiteral("  ") + QString::fromStdString(m.AsString());
    }
  }
  return lines.join(QLatin1Char('\n'));
}

}  // namespace fabricqa::ui
