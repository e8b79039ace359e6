// The comparison dock's "Error vs time…": the accuracy study (app/AccuracyStudy.h) of the scene
// in the window, behind a progress dialog; AccuracyStudyPanel shows its plot with "Save CSV…".
// The study and the plot are app/'s; this file only gathers the view's state and shows them.
#include "ComparisonDock.h"

#include "AccuracyPlot.h"
#include "AccuracyReport.h"
#include "AccuracyStudyPanel.h"
#include "ComparisonView.h"
#include "Document.h"
#include "FrameTimePanel.h"
#include "ReferencePanel.h"
#include "SceneSnapshot.h"

#include <algorithm>

namespace voxlab {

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
  o.frames = frameTime_->frames();
  o.refSupersample = referencePanel_->supersample();
  o.quick = accuracy_->quick();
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
    accuracy_->setStatus(accuracyPlot_.isNull() ? tr("Cancelled; no study yet.")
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
  accuracy_->setStatus(tr("%1: %2 configurations, %3 on the Pareto front.")
                               .arg(accuracyLabel_).arg(accuracyPoints_.size()).arg(front));
  accuracy_->showPlot(accuracyPlot_, accuracyLabel_);
  return true;
}

bool ComparisonDock::saveAccuracyCsv(const QString& path) {
  std::string error;
  if (accuracyPoints_.empty()) error = "no study to save yet";
  else if (writeAccuracyCsv(accuracyPoints_, path.toStdString(), error)) return true;
  fail(tr("Cannot save the study: %1").arg(QString::fromStdString(error)));
  return false;
}

} // namespace voxlab
