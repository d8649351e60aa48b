#include "ui/welcome_panel.h"

#include <QDir>
#include <QEvent>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QUrl>
#include <QVBoxLayout>

#include "core/common/error.h"
#include "core/common/paths.h"
#include "core/common/version.h"
#include "ui/about/gui_library_versions.h"
#include "ui/jobs/job_table_model.h"

namespace fabricqa::ui {
namespace {

enum Row { kLab, kDataFolder, kLogFile, kSettingsFile, kResources, kJobs, kRowCount };

}  // namespace

WelcomePanel::WelcomePanel(JobTableModel* jobs, QString settings_file, QWidget* parent)
    : QWidget(parent), jobs_(jobs), settings_file_(std::move(settings_file)) {
  setObjectName(QStringLiteral("welcomePanel"));
  try {
    resources_ = QString::fromStdString(ResourcesDir());
    resources_ok_ = true;
  } catch (const Error& e) {
    resources_ = QString::fromStdString(e.what());
  }
  for (const auto& [name, version] : GuiLibraryVersions()) {
    if (name == QLatin1String("FabricQA")) continue;
    if (!library_versions_.isEmpty()) library_versions_ += QStringLiteral("  ·  ");
    library_versions_ += name + QLatin1Char(' ') + version;
  }

  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(32, 24, 32, 24);
  title_ = new QLabel(this);
  QFont big = title_->font();
  big.setPointSizeF(big.pointSizeF() * 2.0);
  big.setBold(true);
  title_->setFont(big);
  outer->addWidget(title_);
  subtitle_ = new QLabel(this);
  subtitle_->setWordWrap(true);
  outer->addWidget(subtitle_);

  auto* card = new QFrame(this);
  card->setFrameShape(QFrame::StyledPanel);
  auto* grid = new QGridLayout(card);
  grid->setColumnStretch(1, 1);
  grid->setHorizontalSpacing(18);
  grid->setVerticalSpacing(10);
  for (int row = 0; row < kRowCount; ++row) {
    labels_[row] = new QLabel(card);
    labels_[row]->setAlignment(Qt::AlignRight | Qt::AlignTop);
    values_[row] = new QLabel(card);
    values_[row]->setTextInteractionFlags(Qt::TextBrowserInteraction);
    values_[row]->setOpenExternalLinks(true);
    values_[row]->setWordWrap(true);
    grid->addWidget(labels_[row], row, 0);
    grid->addWidget(values_[row], row, 1);
  }
  values_[kJobs]->setObjectName(QStringLiteral("jobsSummary"));
  outer->addSpacing(12);
  outer->addWidget(card);

  auto* buttons = new QHBoxLayout;
  self_test_button_ = new QPushButton(this);
  open_folder_button_ = new QPushButton(this);
  buttons->addWidget(self_test_button_);
  buttons->addWidget(open_folder_button_);
  buttons->addStretch();
  outer->addSpacing(8);
  outer->addLayout(buttons);
  outer->addStretch();
  connect(self_test_button_, &QPushButton::clicked, this, &WelcomePanel::selfTestRequested);
  connect(open_folder_button_, &QPushButton::clicked, this, &WelcomePanel::openDataFolderRequested);
  connect(jobs_, &JobTableModel::summaryChanged, this, &WelcomePanel::updateJobs);
  retranslateUi();
}

QString WelcomePanel::pathLink(const QString& path) {
  return QStringLiteral("<a href=\"%1\">%2</a>")
      .arg(QUrl::fromLocalFile(path).toString(), QDir::toNativeSeparators(path).toHtmlEscaped());
}

void WelcomePanel::setGeneralSettings(const GeneralSettings& general) {
  general_ = general;
  retranslateUi();
}

QString WelcomePanel::jobsSummaryText() const {
  const JobTableModel::Summary s = jobs_->summary();
  return tr("%1 running, %2 queued, %3 done, %4 failed, %5 cancelled")
      .arg(s.running)
      .arg(s.queued)
      .arg(s.done)
      .arg(s.failed)
      .arg(s.cancelled);
}

void WelcomePanel::updateJobs() { values_[kJobs]->setText(jobsSummaryText()); }

void WelcomePanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void WelcomePanel::retranslateUi() {
  title_->setText(tr("FabricQA %1").arg(QString::fromLatin1(kVersion)));
  subtitle_->setText(tr("3D fabric wrinkle and pilling grading workstation.") + QStringLiteral("<br><small>") +
                     tr("Libraries: %1").arg(library_versions_.toHtmlEscaped()) + QStringLiteral("</small>"));
  labels_[kLab]->setText(tr("Lab:"));
  values_[kLab]->setText(general_.lab_name.isEmpty() ? tr("(not set; see Tools > Settings)")
                                                     : general_.lab_name.toHtmlEscaped());
  labels_[kDataFolder]->setText(tr("Data folder:"));
  values_[kDataFolder]->setText(pathLink(general_.data_folder));
  labels_[kLogFile]->setText(tr("Log file:"));
  values_[kLogFile]->setText(pathLink(QString::fromStdString(DefaultLogPath())));
  labels_[kSettingsFile]->setText(tr("Settings file:"));
  values_[kSettingsFile]->setText(pathLink(settings_file_));
  labels_[kResources]->setText(tr("Resources:"));
  values_[kResources]->setText(resources_ok_ ? pathLink(resources_)
                                             : QStringLiteral("<span style=\"color:#c01c28\">%1</span>")
                                                   .arg(resources_.toHtmlEscaped()));
  labels_[kJobs]->setText(tr("Jobs:"));
  updateJobs();
  self_test_button_->setText(tr("Run &Self-test"));
  open_folder_button_->setText(tr("Open &Data Folder"));
}

}  // namespace fabricqa::ui
