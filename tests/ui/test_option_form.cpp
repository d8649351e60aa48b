// OptionForm turns an OptionSet into widgets and round-trips it through QSettings.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSettings>
#include <QSpinBox>

#include <string>

#include "core/common/option_set.h"
#include "tests/ui/ui_test_main.h"
#include "ui/settings/option_settings.h"
#include "ui/widgets/option_form.h"

using namespace fabricqa;
using namespace fabricqa::ui;

namespace {

struct DemoOptions {
  double offset_mm = 0.25;
  int window_px = 7;
  bool refine = true;
  std::string method = "sgbm";
  std::string label = "lab A";

  void Describe(OptionSet& set) {
    set.Add("offset_mm", &offset_mm, "height offset in mm", -5.0, 5.0);
    set.Add("window_px", &window_px, "matching window in pixels", 1, 99);
    set.Add("refine", &refine, "refine to sub-pixel");
    set.Add("method", &method, "matching method", {"sgbm", "bm"});
    set.Add("label", &label, "free text label");
  }
};

template <typename T>
T* Editor(const OptionForm& form, const char* name) {
  auto* editor = qobject_cast<T*>(form.editor(name));
  if (!editor) qFatal("no editor of the expected type for %s", name);
  return editor;
}

}  // namespace

class TestOptionForm : public QObject {
  Q_OBJECT

 private slots:
  void buildsEditorsFromTheOptionSet() {
    DemoOptions options;
    OptionSet set("demo");
    options.Describe(set);
    OptionForm form(set);
    auto* offset = Editor<QDoubleSpinBox>(form, "offset_mm");
    QCOMPARE(offset->minimum(), -5.0);
    QCOMPARE(offset->maximum(), 5.0);
    QCOMPARE(offset->value(), 0.25);
    auto* window = Editor<QSpinBox>(form, "window_px");
    QCOMPARE(window->minimum(), 1);
    QCOMPARE(window->maximum(), 99);
    QCOMPARE(window->value(), 7);
    QVERIFY(Editor<QCheckBox>(form, "refine")->isChecked());
    auto* method = Editor<QComboBox>(form, "method");
    QCOMPARE(method->count(), 2);
    QCOMPARE(method->currentText(), QStringLiteral("sgbm"));
    QCOMPARE(Editor<QLineEdit>(form, "label")->text(), QStringLiteral("lab A"));
    QVERIFY(form.editor("no_such_option") == nullptr);
  }

  void roundTripsThroughQSettings() {
    QTemporaryDir dir;
    const QString ini = dir.filePath(QStringLiteral("settings.ini"));
    {
      DemoOptions options;
      OptionSet set("demo");
      options.Describe(set);
      OptionForm form(set);
      Editor<QDoubleSpinBox>(form, "offset_mm")->setValue(-1.125);
      Editor<QSpinBox>(form, "window_px")->setValue(11);
      Editor<QCheckBox>(form, "refine")->setChecked(false);
      Editor<QComboBox>(form, "method")->setCurrentText(QStringLiteral("bm"));
      Editor<QLineEdit>(form, "label")->setText(QStringLiteral("Labor Süd"));
      QSettings settings(ini, QSettings::IniFormat);
      form.save(settings);
      // Saving also applied the widgets to the struct.
      QCOMPARE(options.offset_mm, -1.125);
      QCOMPARE(options.window_px, 11);
      QCOMPARE(options.refine, false);
      QCOMPARE(options.method, std::string("bm"));
    }
    QSettings stored(ini, QSettings::IniFormat);
    QCOMPARE(stored.value(QStringLiteral("demo/offset_mm")).toString(), QStringLiteral("-1.125"));
    QCOMPARE(stored.value(QStringLiteral("demo/window_px")).toString(), QStringLiteral("11"));
    QCOMPARE(stored.value(QStringLiteral("demo/refine")).toString(), QStringLiteral("false"));

    DemoOptions loaded;
    OptionSet set("demo");
    loaded.Describe(set);
    OptionForm form(set);
    form.load(stored);
    QCOMPARE(loaded.offset_mm, -1.125);
    QCOMPARE(loaded.window_px, 11);
    QCOMPARE(loaded.refine, false);
    QCOMPARE(loaded.method, std::string("bm"));
    QCOMPARE(loaded.label, std::string("Labor Süd"));
    QCOMPARE(Editor<QDoubleSpinBox>(form, "offset_mm")->value(), -1.125);
    QCOMPARE(Editor<QSpinBox>(form, "window_px")->value(), 11);
    QCOMPARE(Editor<QComboBox>(form, "method")->currentText(), QStringLiteral("bm"));
  }

  void skipsStoredValuesTheOptionRejects() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("stale.ini")), QSettings::IniFormat);
    settings.setValue(QStringLiteral("demo/window_px"), QStringLiteral("500"));  // range is 1..99
    settings.setValue(QStringLiteral("demo/method"), QStringLiteral("census"));  // not a choice
    settings.setValue(QStringLiteral("demo/offset_mm"), QStringLiteral("2.5"));
    DemoOptions options;
    OptionSet set("demo");
    options.Describe(set);
    QCOMPARE(LoadOptionSet(settings, set), 1);
    QCOMPARE(options.window_px, 7);
    QCOMPARE(options.method, std::string("sgbm"));
    QCOMPARE(options.offset_mm, 2.5);
  }

  void resetsToDefaults() {
    DemoOptions options;
    OptionSet set("demo");
    options.Describe(set);
    OptionForm form(set);
    Editor<QSpinBox>(form, "window_px")->setValue(42);
    Editor<QCheckBox>(form, "refine")->setChecked(false);
    form.resetToDefaults();
    form.apply();
    QCOMPARE(options.window_px, 7);
    QCOMPARE(options.refine, true);
  }
};

FABRICQA_QTEST_MAIN(TestOptionForm)
#include "test_option_form.moc"
