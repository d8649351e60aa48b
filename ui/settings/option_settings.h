#pragma once
// The one place an OptionSet becomes persistent settings: every option lives in QSettings under
// "<group>/<name>" as the same text the CLI accepts for its --flag, so a value can be copied
// between a settings file and a command line unchanged.
#include <QString>

#include "core/common/option_set.h"

class QSettings;

namespace fabricqa::ui {

QString OptionSettingsKey(const OptionSet& set, const OptionInfo& option);

// Reads every option QSettings has a value for. A stored value the option rejects (out of range
// after an update, say) is skipped with a logged warning, so a stale settings file can never stop
// the program; the option keeps its current value. Returns the number of values applied.
int LoadOptionSet(const QSettings& settings, OptionSet& set);
void SaveOptionSet(QSettings& settings, const OptionSet& set);

}  // namespace fabricqa::ui
