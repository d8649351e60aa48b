#include "ui/widgets/option_form.h"

#include <QCheckBox>
#include <QCoreApplication>
#include <QEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/settings/option_settings.h"

namespace fabricqa::ui {
namespace {

QString HelpLabel(const std::string& help) {
  QString s = QCoreApplication::translate("Options", help.c_str());
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

// A resolution of 1/10000 of the range (the arrows step by 1/100), more if `value` needs it to
// show exactly; between 2 and 6 decimals.
int DecimalsFor(const OptionInfo& option, double value) {
  const double span = option.max - option.min;
  int decimals = span > 0 ? std::clamp(static_cast<int>(std::ceil(-std::log10(span / 10000.0))), 2, 6) : 2;
  for (; decimals < 6; ++decimals) {
    const double scale = std::pow(10.0, decimals);
    if (std::abs(std::round(value * scale) / scale - value) <= 1e-12 * std::max(1.0, std::abs(value))) break;
  }
  return decimals;
}

int ClampToInt(double v) {
  return static_cast<int>(std::clamp(v, double(std::numeric_limits<int>::min()),
                                     double(std::numeric_limits<int>::max())));
}

}  // namespace

OptionForm::OptionForm(OptionSet& options, QWidget* parent) : QWidget(parent), options_(options) {
  auto* layout = new QFormLayout(this);
  layout->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
  for (const auto& option : options_.options()) {
    QWidget* editor = createEditor(option);
    editor->setObjectName(QString::fromStdString(option.name));
    editors_.push_back(editor);
    if (option.kind == OptionInfo::Kind::kBool) {
      labels_.push_back(nullptr);
      layout->addRow(editor);
    } else {
      auto* label = new QLabel(this);
      label->setBuddy(editor);
      label->setWordWrap(true);
      labels_.push_back(label);
      layout->addRow(label, editor);
    }
  }
  retranslateUi();
  refresh();
}

void OptionForm::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void OptionForm::retranslateUi() {
  for (std::size_t i = 0; i < editors_.size(); ++i) {
    const OptionInfo& option = options_.options()[i];
    editors_[i]->setToolTip(QStringLiteral("%1 (%2)").arg(
        QString::fromStdString(OptionSet::FlagName(option.name)),
        tr("default: %1").arg(QString::fromStdString(option.default_text))));
    if (labels_[i]) {
      labels_[i]->setText(HelpLabel(option.help) + QLatin1Char(':'));
    } else {
      static_cast<QCheckBox*>(editors_[i])->setText(HelpLabel(option.help));
    }
  }
}

QWidget* OptionForm::createEditor(const OptionInfo& option) {
  switch (option.kind) {
    case OptionInfo::Kind::kDouble: {
      auto* spin = new QDoubleSpinBox(this);
      spin->setDecimals(DecimalsFor(option, *std::get<double*>(option.target)));
      spin->setRange(option.min, option.max);
      const double span = option.max - option.min;
      spin->setSingleStep(span > 0 ? std::pow(10.0, std::floor(std::log10(span / 100.0))) : 1.0);
      return spin;
    }
    case OptionInfo::Kind::kInt: {
      auto* spin = new QSpinBox(this);
      spin->setRange(ClampToInt(option.min), ClampToInt(option.max));
      return spin;
    }
    case OptionInfo::Kind::kBool: return new QCheckBox(this);
    case OptionInfo::Kind::kString: {
      if (option.choices.empty()) return new QLineEdit(this);
      auto* combo = new QComboBox(this);
      for (const auto& choice : option.choices) combo->addItem(QString::fromStdString(choice));
      return combo;
    }
  }
  return new QLineEdit(this);
}

std::string OptionForm::editorText(std::size_t i) const {
  QWidget* editor = editors_[i];
  switch (options_.options()[i].kind) {
    case OptionInfo::Kind::kDouble: {
      auto* spin = static_cast<QDoubleSpinBox*>(editor);
      return QString::number(spin->value(), 'g', 17).toStdString();
    }
    case OptionInfo::Kind::kInt: return std::to_string(static_cast<QSpinBox*>(editor)->value());
    case OptionInfo::Kind::kBool: return static_cast<QCheckBox*>(editor)->isChecked() ? "true" : "false";
    case OptionInfo::Kind::kString:
      if (auto* combo = qobject_cast<QComboBox*>(editor)) return combo->currentText().toStdString();
      return static_cast<QLineEdit*>(editor)->text().toStdString();
  }
  return {};
}

void OptionForm::setEditorText(std::size_t i, const std::string& text) {
  QWidget* editor = editors_[i];
  const QString value = QString::fromStdString(text);
  switch (options_.options()[i].kind) {
    case OptionInfo::Kind::kDouble: {
      auto* spin = static_cast<QDoubleSpinBox*>(editor);
      const double v = value.toDouble();
      spin->setDecimals(std::max(spin->decimals(), DecimalsFor(options_.options()[i], v)));
      spin->setValue(v);
      break;
    }
    case OptionInfo::Kind::kInt: static_cast<QSpinBox*>(editor)->setValue(value.toInt()); break;
    case OptionInfo::Kind::kBool: static_cast<QCheckBox*>(editor)->setChecked(text == "true"); break;
    case OptionInfo::Kind::kString:
      if (auto* combo = qobject_cast<QComboBox*>(editor)) {
        combo->setCurrentIndex(combo->findText(value));
      } else {
        static_cast<QLineEdit*>(editor)->setText(value);
      }
      break;
  }
}

void OptionForm::refresh() {
  for (std::size_t i = 0; i < editors_.size(); ++i) {
    setEditorText(i, OptionValueText(options_.options()[i]));
  }
}

void OptionForm::apply() {
  for (std::size_t i = 0; i < editors_.size(); ++i) {
    options_.Set(options_.options()[i].name, editorText(i));
  }
}

void OptionForm::resetToDefaults() {
  for (std::size_t i = 0; i < editors_.size(); ++i) {
    setEditorText(i, options_.options()[i].default_text);
  }
}

void OptionForm::load(const QSettings& settings) {
  LoadOptionSet(settings, options_);
  refresh();
}

void OptionForm::save(QSettings& settings) {
  apply();
  SaveOptionSet(settings, options_);
}

QWidget* OptionForm::editor(const std::string& name) const {
  const OptionInfo* info = options_.Find(name);
  if (!info) return nullptr;
  return editors_[static_cast<std::size_t>(info - options_.options().data())];
}

}  // namespace fabricqa::ui
