#pragma once
// Help > About: what FabricQA is and the exact library versions this process runs with, in a
// table the user can copy into a support request.
#include <QDialog>

class QLabel;
class QPushButton;
class QTableWidget;

namespace fabricqa::ui {

class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  explicit AboutDialog(QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  // "name version" lines, as the Copy button puts them on the clipboard.
  QString versionsText() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

  QLabel* title_;
  QLabel* description_;
  QTableWidget* table_;
  QPushButton* copy_button_;
  QPushButton* close_button_;
};

}  // namespace fabricqa::ui
