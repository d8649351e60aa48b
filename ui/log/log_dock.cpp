#include "ui/log/log_dock.h"

#include <QComboBox>
#include <QEvent>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <chrono>

#include "ui/log/log_sink_bridge.h"

namespace fabricqa::ui {
namespace {

QString ColorFor(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return QStringLiteral("#6a737d");
    case LogLevel::kInfo: return {};
    case LogLevel::kWarning: return QStringLiteral("#9a6700");
    case LogLevel::kError: return QStringLiteral("#c01c28");
  }
  return {};
}

}  // namespace

LogDock::LogDock(QWidget* parent) : QDockWidget(parent) {
  setObjectName(QStringLiteral("logDock"));
  auto* content = new QWidget(this);
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(4, 4, 4, 4);

  auto* bar = new QHBoxLayout;
  level_label_ = new QLabel(content);
  level_combo_ = new QComboBox(content);
  level_combo_->setObjectName(QStringLiteral("logLevelCombo"));
  level_combo_->setSizeAdjustPolicy(QComboBox::AdjustToContents);  // texts change with the language
  level_combo_->addItems({QString(), QString(), QString(), QString()});  // texts in retranslateUi
  level_label_->setBuddy(level_combo_);
  clear_button_ = new QPushButton(content);
  bar->addWidget(level_label_);
  bar->addWidget(level_combo_);
  bar->addStretch();
  bar->addWidget(clear_button_);
  layout->addLayout(bar);

  view_ = new QPlainTextEdit(content);
  view_->setObjectName(QStringLiteral("logView"));
  view_->setReadOnly(true);
  view_->setLineWrapMode(QPlainTextEdit::NoWrap);
  view_->setMaximumBlockCount(kMaxRecords);
  view_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  layout->addWidget(view_);
  setWidget(content);

  level_combo_->setCurrentIndex(static_cast<int>(minimum_level_));
  connect(level_combo_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index >= 0) setMinimumLevel(static_cast<LogLevel>(index));
  });
  connect(clear_button_, &QPushButton::clicked, this, [this] {
    records_.clear();
    view_->clear();
  });

  bridge_ = new LogSinkBridge(this);
  connect(bridge_, &LogSinkBridge::recordArrived, this, &LogDock::append);
  connect(bridge_, &LogSinkBridge::recordsDropped, this, &LogDock::appendDropNotice);
  retranslateUi();
}

void LogDock::setMinimumLevel(LogLevel level) {
  if (level == minimum_level_) return;
  minimum_level_ = level;
  level_combo_->setCurrentIndex(static_cast<int>(level));
  rebuild();
}

void LogDock::append(const LogRecord& record) {
  records_.push_back(record);
  if (records_.size() > static_cast<std::size_t>(kMaxRecords)) records_.pop_front();
  showRecord(record);
}

void LogDock::appendDropNotice(int count) {
  // Shown as a record of its own so it survives filtering; it never reaches the logger, which
  // already has every line in the file.
  append({std::chrono::system_clock::now(), LogLevel::kWarning,
          tr("%n log line(s) not shown here (too many at once); the log file has them", nullptr, count)
              .toStdString()});
}

void LogDock::showRecord(const LogRecord& record) {
  if (record.level < minimum_level_) return;
  const QString line = QString::fromStdString(FormatLogRecord(record)).toHtmlEscaped();
  const QString color = ColorFor(record.level);
  view_->appendHtml(color.isEmpty() ? line
                                    : QStringLiteral("<span style=\"color:%1\">%2</span>").arg(color, line));
}

void LogDock::rebuild() {
  view_->clear();
  for (const auto& record : records_) showRecord(record);
}

void LogDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDockWidget::changeEvent(event);
}

void LogDock::retranslateUi() {
  setWindowTitle(tr("Log"));
  level_label_->setText(tr("&Show:"));
  level_combo_->setItemText(0, tr("Debug and above"));
  level_combo_->setItemText(1, tr("Info and above"));
  level_combo_->setItemText(2, tr("Warnings and errors"));
  level_combo_->setItemText(3, tr("Errors only"));
  clear_button_->setText(tr("Clear"));
}

}  // namespace fabricqa::ui
