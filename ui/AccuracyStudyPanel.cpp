#include "AccuracyStudyPanel.h"

#include "AccuracyPlot.h"
#include "LastFolder.h"

#include <QCheckBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QVBoxLayout>

namespace voxlab {

namespace {
constexpr const char* kFullKey = "comparison/accuracyFull";
} // namespace

AccuracyStudyPanel::AccuracyStudyPanel(int studySize, QWidget* parent) : QGroupBox(tr("Accuracy study"), parent) {
  setObjectName("comparisonAccuracyPanel");
  auto* v = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  run_ = new QPushButton(tr("Error vs time…"), this);
  run_->setObjectName("comparisonAccuracy");
  run_->setToolTip(tr("The accuracy study of this scene (as `voxlab bench accuracy`): the left side's "
                      "reference, then our mapper's filters, steps and knobs and VTK's mappers, "
                      "each timed and compared with it at %1×%1")
                       .arg(studySize));
  full_ = new QCheckBox(tr("Full"), this);
  full_->setObjectName("comparisonAccuracyFull");
  full_->setToolTip(tr("All the variants (slower) rather than the quick set"));
  full_->setChecked(QSettings().value(kFullKey, false).toBool());
  row->addWidget(run_, 1);
  row->addWidget(full_);
  v->addLayout(row);
  status_ = new QLabel(tr("No study yet."), this);
  status_->setObjectName("comparisonAccuracyStatus");
  status_->setWordWrap(true);
  v->addWidget(status_);
  connect(full_, &QCheckBox::toggled, this, [](bool on) { QSettings().setValue(kFullKey, on); });
  connect(run_, &QPushButton::clicked, this, &AccuracyStudyPanel::runRequested);
}

bool AccuracyStudyPanel::quick() const { return !full_->isChecked(); }
void AccuracyStudyPanel::setStatus(const QString& text) { status_->setText(text); }

void AccuracyStudyPanel::showPlot(const QImage& plot, const QString& label) {
  if (!plotDialog_) {
    plotDialog_ = new QDialog(this);
    plotDialog_->setObjectName("accuracyPlotDialog");
    auto* v = new QVBoxLayout(plotDialog_);
    auto* scroll = new QScrollArea(plotDialog_);
    plotImage_ = new QLabel(scroll);
    plotImage_->setObjectName("accuracyPlotImage");
    scroll->setWidget(plotImage_);
    v->addWidget(scroll, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, plotDialog_);
    QPushButton* save = buttons->addButton(tr("Save CSV…"), QDialogButtonBox::ActionRole);
    save->setObjectName("accuracySaveCsv");
    connect(buttons, &QDialogButtonBox::rejected, plotDialog_, &QDialog::hide);
    connect(save, &QPushButton::clicked, this, [this] {
      const QString path = QFileDialog::getSaveFileName(plotDialog_, tr("Save the study as CSV"),
                                                        inLastFolder("accuracy.csv"), tr("CSV (*.csv)"));
      rememberFolder(path);
      if (!path.isEmpty()) emit saveCsvRequested(path);
    });
    v->addWidget(buttons);
    plotDialog_->resize(kAccuracyPlotWidth + 40, kAccuracyPlotHeight + 80);
  }
  plotDialog_->setWindowTitle(tr("Error vs time: %1").arg(label));
  plotImage_->setPixmap(QPixmap::fromImage(plot));
  plotImage_->resize(plot.size());
  plotDialog_->show();
  plotDialog_->raise();
}

} // namespace voxlab
