// The comparison dock's "Error vs time…": the accuracy study (app/AccuracyStudy.h) of the scene
// in the window, behind a progress dialog, and its plot in a small dialog with "Save CSV…".
// The study and the plot are app/'s; this file only gathers the view's state and shows them.
#include "ComparisonDock.h"

#include "LastFolder.h"

#include "AccuracyPlot.h"
#include "AccuracyReport.h"
#include "ComparisonView.h"
#include "Document.h"
#include "SceneSnapshot.h"
#include "VtkViewport.h"

#include <QApplication>
#include <QCheckBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QProgressDialog>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace voxlab {

QWidget* ComparisonDock::buildAccuracyGroup(QWidget* parent) {
  auto* box = new QGroupBox(tr("Accuracy study"), parent);
  auto* v = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  accuracyButton_ = new QPushButton(tr("Error vs time…"), box);
  accuracyButton_->setObjectName("comparisonAccuracy");
  accuracyButton_->setToolTip(tr("The accuracy study of this scene (as `voxlab bench accuracy`): the left side's "
                                 "reference, then our mapper's filters, steps and knobs and VTK's mappers, "
                                 "each timed and compared with it at %1×%1")
                                  .arg(kStudySize));
  accuracyFull_ = new QCheckBox(tr("Full"), box);
  accuracyFull_->setObjectName("comparisonAccuracyFull");
  accuracyFull_->setToolTip(tr("All the variants (slower) rather than the quick set"));
  accuracyFull_->setChecked(QSettings().value("comparison/accuracyFull", false).toBool());
  row->addWidget(accuracyButton_, 1);
  row->addWidget(accuracyFull_);
  v->addLayout(row);
  accuracyStatus_ = new QLabel(tr("No study yet."), box);
  accuracyStatus_->setObjectName("comparisonAccuracyStatus");
  accuracyStatus_->setWordWrap(true);
  v->addWidget(accuracyStatus_);
  connect(accuracyFull_, &QCheckBox::toggled, this,
          [](bool on) { QSettings().setValue("comparison/accuracyFull", on); });
  connect(accuracyButton_, &QPushButton::clicked, this, [this] { runAccuracyStudy(); });
  return box;
}

bool ComparisonDock::runAccuracyStudy() {
  if (busy_) return false;
  if (!document_->hasVolume()) {
    fail(tr("Open a volume to study."));
    return false;
  }
  ComparisonScene& scene = view_->scene();
  const Technique& left = scene.technique(Side::Left);
  const std::string mode = core::modeName(left.mode);
  StudyOptions o;
  o.width = o.height = kStudySize;
  o.frames = frames_->value();
  o.refSupersample = supersample_->value();
  o.quick = !accuracyFull_->isChecked();
  o.isoValue = left.front.isoValue; // NaN: as the command chooses
  ModalRun run(*this,
               tr("Accuracy study of this scene (%1, %2×%2, %3 variants)…")
                   .arg(QString::fromStdString(mode)).arg(kStudySize)
                   .arg(o.quick ? tr("quick") : tr("all")),
               "accuracyProgress");
  run.onProgress([this](double fraction) { emit accuracyProgress(fraction); });
  const StudyProgress report = [&run](double fraction, const std::string& what) { // on the worker
    return run.report(fraction, tr("Accuracy study of this scene: %1…").arg(QString::fromStdString(what)));
  };
  // The study renders in offscreen windows of its own on a worker, from copies of the scene.
  const SceneSnapshot snap = snapshotScene(document_->volume(), scene.camera(), scene.property(Side::Left), nullptr,
                                           left, Technique{});
  std::string error;
  std::vector<AccuracyPoint> points;
  run.run([&] { points = studyScene(snap.volume, snap.property[0], snap.camera, mode, o, report, nullptr, error); });
  run.finish();
  if (error == "cancelled") {
    accuracyStatus_->setText(accuracyPlot_.isNull() ? tr("Cancelled; no study yet.")
                                                    : tr("Cancelled; the previous study (%1) stays.").arg(accuracyLabel_));
    return false;
  }
  if (!error.empty() || points.empty()) {
    fail(tr("Cannot run the accuracy study: %1")
             .arg(error.empty() ? tr("no configuration rendered") : QString::fromStdString(error)));
    return false;
  }
  const std::string dataset = points.front().dataset;
  QImage plot = drawAccuracyPlot(points, dataset + ", " + mode + " (this view): mean dE76 against the reference vs frame time");
  if (plot.isNull()) {
    fail(tr("Cannot draw the accuracy plot."));
    return false;
  }
  accuracyPoints_ = std::move(points);
  accuracyPlot_ = std::move(plot);
  const auto front = std::count_if(accuracyPoints_.begin(), accuracyPoints_.end(),
                                   [](const AccuracyPoint& p) { return p.pareto; });
  accuracyLabel_ = tr("%1, %2, %3×%3").arg(QString::fromStdString(dataset), QString::fromStdString(mode)).arg(kStudySize);
  accuracyStatus_->setText(tr("%1: %2 configurations, %3 on the Pareto front.")
                               .arg(accuracyLabel_).arg(accuracyPoints_.size()).arg(front));
  showAccuracyPlot();
  return true;
}

void ComparisonDock::showAccuracyPlot() {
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
      if (!path.isEmpty()) saveAccuracyCsv(path);
    });
    v->addWidget(buttons);
    plotDialog_->resize(kAccuracyPlotWidth + 40, kAccuracyPlotHeight + 80);
  }
  plotDialog_->setWindowTitle(tr("Error vs time: %1").arg(accuracyLabel_));
  plotImage_->setPixmap(QPixmap::fromImage(accuracyPlot_));
  plotImage_->resize(accuracyPlot_.size());
  plotDialog_->show();
  plotDialog_->raise();
}

bool ComparisonDock::saveAccuracyCsv(const QString& path) {
  std::string error;
  if (accuracyPoints_.empty()) error = "no study to save yet";
  else if (writeAccuracyCsv(accuracyPoints_, path.toStdString(), error)) return true;
  fail(tr("Cannot save the study: %1").arg(QString::fromStdString(error)));
  return false;
}

} // namespace voxlab
