#pragma once
// The Log dock: the same records the log file receives, filtered by level. Keeps the newest
// kMaxRecords so a long session stays responsive; the file has everything.
#include <QDockWidget>

#include <deque>

#include "core/common/log.h"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace fabricqa::ui {

class LogSinkBridge;

class LogDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit LogDock(QWidget* parent = nullptr);

  void setMinimumLevel(LogLevel level);
  LogLevel minimumLevel() const { return minimum_level_; }
  QPlainTextEdit* view() const { return view_; }

  static constexpr int kMaxRecords = 5000;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void append(const LogRecord& record);
  void appendDropNotice(int count);
  void rebuild();
  void showRecord(const LogRecord& record);

  LogSinkBridge* bridge_;
  std::deque<LogRecord> records_;
  LogLevel minimum_level_ = LogLevel::kInfo;
  QLabel* level_label_;
  QComboBox* level_combo_;
  QPushButton* clear_button_;
  QPlainTextEdit* view_;
};

}  // namespace fabricqa::ui
