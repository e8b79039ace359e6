#include "ComparisonDock.h"

#include "DockControls.h"

#include "AccuracyStudyPanel.h"
#include "ComparisonImageWidget.h"
#include "ComparisonView.h"
#include "Document.h"
#include "FrameTimePanel.h"
#include "RayProbePanel.h"
#include "ReferencePanel.h"
#include "SceneSetup.h"
#include "SceneSnapshot.h"
#include "VtkViewport.h"

#include <QJsonDocument>
#include <QProgressDialog>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkVolumeProperty.h>

namespace voxlab {

ComparisonDock::ComparisonDock(ComparisonView* view, Document* document, QWidget* parent)
    : QDockWidget(parent), view_(view), document_(document) {
  setObjectName("ComparisonDock");
  setDockTitles(this, tr("Compare"), tr("Comparison"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  difference_ = new DifferencePanel(kDebounceMs, body);
  frameTime_ = new FrameTimePanel(body);
  referencePanel_ = new ReferencePanel(body);
  accuracy_ = new AccuracyStudyPanel(kStudySize, body);
  probe_ = new RayProbePanel(view_, body);
  layout->addWidget(difference_, 1);
  layout->addWidget(frameTime_);
  layout->addWidget(referencePanel_);
  layout->addWidget(accuracy_);
  layout->addWidget(probe_);
  setScrollingWidget(this, body);

  connect(difference_, &DifferencePanel::compareRequested, this, [this] { compare(); });
  const auto compareAgain = [this] {
    if (sides_.ok) updateDifference(); // the same images, another target, unit or white point
  };
  connect(difference_, &DifferencePanel::targetChanged, this, compareAgain);
  connect(difference_, &DifferencePanel::differenceChanged, this, compareAgain);
  connect(difference_->image(), &ComparisonImageWidget::pixelClicked, probe_, &RayProbePanel::probe);
  connect(frameTime_, &FrameTimePanel::measureRequested, this, [this] { measure(); });
  connect(referencePanel_, &ReferencePanel::renderRequested, this, [this] { renderReferenceNow(); });
  connect(accuracy_, &AccuracyStudyPanel::runRequested, this, [this] { runAccuracyStudy(); });
  connect(accuracy_, &AccuracyStudyPanel::saveCsvRequested, this, &ComparisonDock::saveAccuracyCsv);

  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(kDebounceMs);
  connect(debounce_, &QTimer::timeout, this, [this] {
    if (isVisible() && difference_->autoCompare() && !busy_) compare();
  });
  // The view changed: compare again once it has rested for a moment.
  connect(view_->viewport(), &VtkViewport::frameRendered, this, &ComparisonDock::scheduleUpdate);
  connect(document_, &Document::volumeChanged, this, [this] {
    reference_ = {}; // a reference of another volume means nothing
    referencePanel_->setStatus(tr("No reference yet."));
  });
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    if (shown) scheduleUpdate();
  });
}

ComparisonDock::~ComparisonDock() = default;

void ComparisonDock::setTarget(Target target) { difference_->setTarget(target); }
ComparisonDock::Target ComparisonDock::target() const { return difference_->target(); }
QDialog* ComparisonDock::accuracyPlotDialog() const { return accuracy_->plotDialog(); }

void ComparisonDock::scheduleUpdate() {
  if (busy_) {
    changedWhileBusy_ = true; // the run works on the scene as it was when it started
    return;
  }
  if (isVisible() && difference_->autoCompare()) debounce_->start();
}

void ComparisonDock::fail(const QString& why) {
  lastError_ = why;
  difference_->setStatus(why);
  emit compared(false);
}

QString ComparisonDock::sideName(Side side) const {
  const Technique& t = view_->scene().technique(side);
  return QString("%1 %2").arg(QString::fromStdString(view_->scene().mapperId(side)), QString::fromLatin1(core::modeName(t.mode)));
}

bool ComparisonDock::sideSize(int& width, int& height) {
  // One side's pixels: the left renderer covers half the window side by side, all of it alone.
  const int* size = view_->scene().renderer(Side::Left)->GetSize();
  width = size[0];
  height = size[1];
  if (width < 16 || height < 16) {
    fail(tr("The view is too small (or not shown yet) to compare."));
    return false;
  }
  return true;
}

SidesRequest ComparisonDock::sidesRequest(int width, int height, int frames) const {
  SidesRequest r;
  ComparisonScene& scene = view_->scene();
  for (Side side : {Side::Left, Side::Right}) {
    ComparedSide& c = r.sides[static_cast<int>(side)];
    c.mapper = scene.mapperId(side);
    c.technique = scene.technique(side);
    c.property = scene.property(side);
  }
  r.camera = scene.camera();
  r.width = width;
  r.height = height;
  r.timedFrames = frames;
  return r;
}

std::string ComparisonDock::referenceKey(Side side, int width, int height) const {
  // Everything the reference of one side depends on: its render settings, the transfer functions,
  // the plane, the camera and the size; not the mappers.
  Session s = document_->session();
  s.camera = captureCamera(view_->scene().camera());
  s.sides[1 - static_cast<int>(side)] = SideSettings{};
  s.sides[static_cast<int>(side)].mapper.clear();
  s.sideBySide = true;
  s.linked = false;
  return QJsonDocument(sessionToJson(s)).toJson(QJsonDocument::Compact).toStdString() + "@" +
         std::to_string(width) + "x" + std::to_string(height);
}

bool ComparisonDock::compare() { return render(0); }
bool ComparisonDock::measure() { return render(frameTime_->frames()); }

bool ComparisonDock::render(int frames) {
  if (busy_) return false;
  if (!document_->hasVolume()) {
    fail(tr("Open a volume to compare."));
    return false;
  }
  int w = 0, h = 0;
  if (!sideSize(w, h)) return false;
  // Both sides render offscreen on a worker, from copies of the scene: the window stays usable.
  SceneSnapshot scene;
  const SidesRequest request = detached(sidesRequest(w, h, frames), scene);
  if (frames > 0) frameTime_->setTiming(tr("Measuring %1 frames of each side…").arg(frames));
  ModalRun run(*this,
               frames > 0 ? tr("Measuring %1 frames of each side offscreen (%2×%3)…").arg(frames).arg(w).arg(h)
                          : tr("Rendering both sides offscreen (%1×%2)…").arg(w).arg(h),
               "comparisonProgress", kShowProgressAfterMs, Qt::NonModal);
  run.dialog().setRange(0, 0); // one offscreen render: no fraction to show
  SidesResult r;
  run.run([&] { r = renderSides(scene.volume, request); });
  const bool cancelled = run.cancelled();
  run.finish();
  if (cancelled) {
    difference_->setStatus(tr("Cancelled; the previous comparison stays."));
    if (frames > 0) showTiming();
    return false;
  }
  if (!r.ok) {
    fail(tr("Cannot render the sides: %1").arg(QString::fromStdString(r.error)));
    return false;
  }
  sides_ = std::move(r);
  showTiming();
  return updateDifference();
}

SidesRequest ComparisonDock::detached(SidesRequest r, SceneSnapshot& keep) const {
  keep = snapshotScene(document_->volume(), r.camera, r.sides[0].property, r.sides[1].property, r.sides[0].technique,
                       r.sides[1].technique);
  r.camera = keep.camera;
  for (int i = 0; i < 2; ++i) {
    r.sides[i].property = keep.property[i];
    r.sides[i].technique = keep.technique[i];
  }
  return r;
}

void ComparisonDock::showTiming() {
  const int n = sides_.timedFrames;
  const QString how = n > 0 ? tr("median of %1 frames after a warm-up").arg(n) : tr("one frame, including uploads (press Measure)");
  const double* ms = n > 0 ? sides_.medianFrameMs : sides_.firstFrameMs;
  frameTime_->setTiming(tr("Left (%1): <b>%2 ms</b><br>Right (%3): <b>%4 ms</b><br>%5, offscreen at %6×%7 per side.")
                       .arg(sideName(Side::Left)).arg(ms[0], 0, 'f', 1)
                       .arg(sideName(Side::Right)).arg(ms[1], 0, 'f', 1)
                       .arg(how).arg(sides_.image[0].width).arg(sides_.image[0].height));
}

bool ComparisonDock::updateDifference() {
  const Target t = target();
  const RgbImage* a = &sides_.image[0];
  const RgbImage* b = &sides_.image[1];
  QString nameA = tr("Left"), nameB = tr("Right");
  difference_->setStatus({});
  if (t != Target::LeftVsRight) {
    const Side side = t == Target::LeftVsReference ? Side::Left : Side::Right;
    if (!hasReference()) {
      result_ = {};
      difference_->clearDifference();
      fail(tr("No reference yet: press Render Reference."));
      return false;
    }
    a = &sides_.image[static_cast<int>(side)];
    b = &reference_;
    nameA = side == Side::Left ? tr("Left") : tr("Right");
    nameB = tr("Reference");
    if (referenceKey_ != referenceKey(side, a->width, a->height) || referenceSide_ != side) {
      difference_->setStatus(tr("The reference was made for %1; the view or the settings have changed since. "
                          "Render it again for a fair comparison.").arg(referenceLabel_));
    }
  }
  DifferenceResult d = compareRgbImages(*a, *b, difference_->mode(), difference_->heatMax());
  if (!d.ok) {
    result_ = {};
    fail(QString::fromStdString(d.error));
    return false;
  }
  result_ = std::move(d);
  lastError_.clear();
  difference_->showDifference(nameA, nameB, *a, *b, result_);
  emit compared(true);
  return true;
}

bool ComparisonDock::renderReferenceNow() {
  if (busy_) return false;
  if (!document_->hasVolume()) {
    fail(tr("Open a volume to render a reference of."));
    return false;
  }
  int w = 0, h = 0;
  if (!sideSize(w, h)) return false;
  const Side side = target() == Target::RightVsReference ? Side::Right : Side::Left;
  ReferenceRequest r;
  SceneSnapshot scene;
  const SidesRequest sides = detached(sidesRequest(w, h, 0), scene);
  r.side = sides.sides[static_cast<int>(side)];
  r.camera = sides.camera;
  r.width = w;
  r.height = h;
  r.supersample = referencePanel_->supersample();
  ModalRun run(*this,
               tr("Rendering the converged reference of the %1 side (%2×%3, %4 rays per pixel)…")
                   .arg(side == Side::Left ? tr("left") : tr("right")).arg(w).arg(h)
                   .arg(r.supersample * r.supersample),
               "referenceProgress");
  run.onProgress([this](double fraction) { emit referenceProgress(fraction); });
  r.progress = [&run](double fraction) { return run.report(fraction); }; // on the worker
  ReferenceResult result;
  run.run([&] { result = voxlab::renderReference(scene.volume, r); });
  run.finish();
  if (result.cancelled) {
    referencePanel_->setStatus(hasReference() ? tr("Cancelled; the previous reference (%1) stays.").arg(referenceLabel_)
                                             : tr("Cancelled; no reference yet."));
    return false;
  }
  if (!result.ok) {
    fail(tr("Cannot render the reference: %1").arg(QString::fromStdString(result.error)));
    return false;
  }
  reference_ = std::move(result.image);
  referenceSide_ = side;
  referenceKey_ = referenceKey(side, w, h);
  referenceLabel_ = tr("the %1 side's settings (%2), %3×%4")
                        .arg(side == Side::Left ? tr("left") : tr("right"),
                             QString::fromLatin1(core::modeName(r.side.technique.mode)))
                        .arg(w).arg(h);
  referencePanel_->setStatus(tr("Reference of %1, %2 rays per pixel, in %3 s.")
                                .arg(referenceLabel_).arg(r.supersample * r.supersample)
                                .arg(result.ms / 1000.0, 0, 'f', 1));
  if (target() == Target::LeftVsRight) {
    setTarget(side == Side::Left ? Target::LeftVsReference : Target::RightVsReference); // compares
  }
  return sides_.ok ? updateDifference() : compare();
}

} // namespace voxlab
