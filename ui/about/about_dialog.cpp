#include "ui/about/about_dialog.h"

#include <QApplication>
#include <QClipboard>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/common/version.h"
#include "ui/about/gui_library_versions.h"

namespace fabricqa::ui {

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("aboutDialog"));
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(this);
  QFont big = title_->font();
  big.setPointSizeF(big.pointSizeF() * 1.5);
  big.setBold(true);
  title_->setFont(big);
  layout->addWidget(title_);
  description_ = new QLabel(this);
  description_->setWordWrap(true);
  layout->addWidget(description_);

  const auto versions = GuiLibraryVersions();
  table_ = new QTableWidget(static_cast<int>(versions.size()), 2, this);
  table_->setObjectName(QStringLiteral("libraryTable"));
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int row = 0; row < static_cast<int>(versions.size()); ++row) {
    table_->setItem(row, 0, new QTableWidgetItem(versions[static_cast<std::size_t>(row)].first));
    table_->setItem(row, 1, new QTableWidgetItem(versions[static_cast<std::size_t>(row)].second));
  }
  table_->resizeColumnToContents(0);
  layout->addWidget(table_);

  auto* buttons = new QHBoxLayout;
  copy_button_ = new QPushButton(this);
  close_button_ = new QPushButton(this);
  close_button_->setDefault(true);
  buttons->addWidget(copy_button_);
  buttons->addStretch();
  buttons->addWidget(close_button_);
  layout->addLayout(buttons);
  connect(copy_button_, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(versionsText()); });
  connect(close_button_, &QPushButton::clicked, this, &QDialog::accept);
  retranslateUi();
  resize(460, 420);
}

QString AboutDialog::versionsText() const {
  QString text;
  for (int row = 0; row < table_->rowCount(); ++row) {
    text += table_->item(row, 0)->text() + QLatin1Char(' ') + table_->item(row, 1)->text() + QLatin1Char('\n');
  }
  return text;
}

void AboutDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDialog::changeEvent(event);
}

void AboutDialog::retranslateUi() {
  setWindowTitle(tr("About FabricQA"));
  title_->setText(tr("FabricQA %1").arg(QString::fromLatin1(kVersion)));
  description_->setText(
      tr("A workstation for textile QA labs: it reconstructs a fabric specimen's surface in 3D "
         "from a calibrated stereo pair of cameras and grades wrinkling and pilling from it."));
  table_->setHorizontalHeaderLabels({tr("Library"), tr("Version")});
  copy_button_->setText(tr("&Copy versions"));
  close_button_->setText(tr("Close"));
}

}  // namespace fabricqa::ui
