#include "ComparisonView.h"

#include "Document.h"
#include "DockControls.h"
#include "MinIpCoverage.h"
#include "OffscreenRender.h"
#include "VtkViewport.h"
#include "WindowLevel.h"
#include "vtk/MapperCatalog.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QSignalBlocker>
#include <QStyle>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdlib>

namespace voxlab {
namespace {
constexpr int kMapperChars = 9; // "VTK GPU r…" at the narrowest

// A picker as wide as its longest item when there is room, and down to `chars` characters
// (plus its arrow) in a narrow window.
void shrinkable(QComboBox* combo, int chars) {
  combo->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  combo->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  const int arrow = combo->style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 2 * combo->style()->pixelMetric(QStyle::PM_ComboBoxFrameWidth) + 8;
  combo->setMinimumWidth(chars * combo->fontMetrics().averageCharWidth() + arrow);
}
} // namespace

ComparisonView::ComparisonView(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  viewport_ = new VtkViewport(this);
  viewport_->setObjectName("viewport");
  scene_ = std::make_unique<ComparisonScene>(viewport_->renderWindow());
  // Our mapper computes still frames on a worker; a finished one asks for a paint (queued to
  // this thread: the callback runs on the worker). The scene cancels its jobs before it goes,
  // and it goes before the viewport.
  VtkViewport* vp = viewport_;
  scene_->setAsyncFrames([vp] { QMetaObject::invokeMethod(vp, &VtkViewport::requestRender, Qt::QueuedConnection); });

  auto* header = new QHBoxLayout;
  header->setContentsMargins(4, 2, 4, 2);
  auto sideHeader = [&](Side side) {
    auto* w = new QWidget(this);
    auto* row = new QHBoxLayout(w);
    row->setContentsMargins(0, 0, 0, 0);
    const int i = static_cast<int>(side);
    combo_[i] = makeMapperCombo(side);
    row->addWidget(combo_[i]);
    mode_[i] = makeModeCombo(side);
    row->addWidget(mode_[i]);
    time_[i] = new QLabel(tr("—"), w);
    time_[i]->setObjectName(side == Side::Left ? "leftFrameTime" : "rightFrameTime");
    // Room for any time, so the header does not jump as the numbers change.
    time_[i]->setMinimumWidth(time_[i]->fontMetrics().horizontalAdvance(tr("9999.9 ms")));
    time_[i]->setSizePolicy(QSizePolicy::Minimum, QSizePolicy::Preferred);
    row->addWidget(time_[i]);
    row->addStretch(1);
    return w;
  };
  header->addWidget(sideHeader(Side::Left), 1);
  rightHeader_ = sideHeader(Side::Right);
  header->addWidget(rightHeader_, 1);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(header);
  layout->addWidget(viewport_, 1);

  connect(viewport_, &VtkViewport::frameRendered, this, &ComparisonView::updateTimes);
  connect(viewport_, &VtkViewport::interactionFinished, this, &ComparisonView::cameraMoved);
  for (int i = 0; i < 2; ++i) {
    emptyHint_[i] = new QLabel(viewport_); // text: updateEmptyHints
    emptyHint_[i]->setObjectName(i == 0 ? "leftEmptyHint" : "rightEmptyHint");
    emptyHint_[i]->setWordWrap(true);
    emptyHint_[i]->setAlignment(Qt::AlignCenter);
    emptyHint_[i]->setStyleSheet("color: #e8e8e8; background: rgba(40, 44, 52, 210); padding: 8px; border-radius: 4px;");
    emptyHint_[i]->hide();
  }
  // Looked at after each frame (layout changes included) and each edit of the document.
  emptyCheck_ = new QTimer(this);
  emptyCheck_->setSingleShot(true);
  emptyCheck_->setInterval(0);
  connect(emptyCheck_, &QTimer::timeout, this, &ComparisonView::updateEmptyHints);
  connect(viewport_, &VtkViewport::frameRendered, emptyCheck_, qOverload<>(&QTimer::start));
  connect(document_, &Document::propertyChanged, emptyCheck_, qOverload<>(&QTimer::start));
  connect(document_, &Document::volumeChanged, this, &ComparisonView::onVolumeChanged);
  connect(document_, &Document::propertyChanged, this, &ComparisonView::applyDocument);
  applyDocument();
}

void ComparisonView::applyDocument() {
  const Session& session = document_->session();
  for (Side side : {Side::Left, Side::Right}) {
    const int i = static_cast<int>(side);
    const SideSettings& s = session.sides[static_cast<std::size_t>(i)];
    const bool newMapper = scene_->mapperId(side) != s.mapper && scene_->setMapper(side, s.mapper);
    scene_->setProperty(side, document_->property(i));
    scene_->setTechnique(side, document_->technique(i));
    {
      const QSignalBlocker blockMapper(combo_[i]), blockMode(mode_[i]);
      combo_[i]->setCurrentIndex(combo_[i]->findData(QString::fromStdString(scene_->mapperId(side))));
      mode_[i]->setCurrentIndex(mode_[i]->findData(static_cast<int>(s.mode)));
    }
    updateModeHint(side);
    updateThreadHint(side);
    if (newMapper) {
      time_[i]->setText(tr("—"));
      emit mapperChanged(side, QString::fromStdString(s.mapper));
    }
  }
  render();
}

void ComparisonView::setInteracting(bool interacting) {
  // While a dock control is dragged the view renders as while the camera moves: coarser.
  vtkRenderWindowInteractor* i = viewport_->interactor();
  viewport_->renderWindow()->SetDesiredUpdateRate(interacting ? i->GetDesiredUpdateRate() : i->GetStillUpdateRate());
  render();
}

ComparisonView::~ComparisonView() = default;

QComboBox* ComparisonView::makeMapperCombo(Side side) {
  auto* combo = new QComboBox(this);
  combo->setObjectName(side == Side::Left ? "leftMapper" : "rightMapper");
  // Narrow windows shorten the label rather than widen the window; the full name is in the list.
  shrinkable(combo, kMapperChars);
  combo->setToolTip(side == Side::Left ? tr("The left view's mapper") : tr("The right view's mapper"));
  for (const auto& m : mapperCatalog()) {
    combo->addItem(QString::fromStdString(m.label), QString::fromStdString(m.id));
    combo->setItemData(combo->count() - 1, QString::fromStdString(m.description), Qt::ToolTipRole);
  }
  combo->setCurrentIndex(combo->findData(QString::fromStdString(scene_->mapperId(side))));
  connect(combo, &QComboBox::currentIndexChanged, this, [this, combo, side](int) {
    setMapper(side, combo->currentData().toString().toStdString());
  });
  return combo;
}

QComboBox* ComparisonView::makeModeCombo(Side side) {
  auto* combo = new QComboBox(this);
  combo->setObjectName(side == Side::Left ? "leftMode" : "rightMode");
  combo->setSizeAdjustPolicy(QComboBox::AdjustToContents); // the mode names are short: always whole
  fillModeCombo(combo);
  connect(combo, &QComboBox::currentIndexChanged, this, [this, combo, side](int) {
    setMode(side, static_cast<core::RenderMode>(combo->currentData().toInt()));
  });
  return combo;
}

void ComparisonView::setMode(Side side, core::RenderMode mode) {
  // Linked sides (render settings dock) take the mode together, from either picker.
  Session s = document_->session();
  bool changed = false;
  for (int i = 0; i < 2; ++i) {
    if ((i == static_cast<int>(side) || s.linked) && s.side(i).mode != mode) {
      s.side(i).mode = mode;
      changed = true;
    }
  }
  if (changed) {
    document_->setSession(s); // comes back through applyDocument
  }
}

void ComparisonView::updateModeHint(Side side) {
  // A mode the side's mapper lacks renders its fallback (the catalogue's): say so instead of failing quietly.
  const int i = static_cast<int>(side);
  const MapperEntry* mapper = findMapper(scene_->mapperId(side));
  const core::RenderMode m = scene_->technique(side).mode;
  const bool supported = !mapper || mapper->supports(m);
  mode_[i]->setToolTip(supported ? tr("Rendering mode")
                                 : tr("%1 has no %2 mode: this side renders %3")
                                       .arg(QString::fromStdString(mapper->label), QString::fromLatin1(core::modeName(m)),
                                            QString::fromStdString(mapper->fallback)));
  mode_[i]->setStyleSheet(supported ? QString() : QString("color: #c08000"));
}

void ComparisonView::updateThreadHint(Side side) {
  // Where the UI waits: VTK's mappers draw inside VTK's render call, on this thread.
  const int i = static_cast<int>(side);
  const QString hint = scene_->rendersOffUiThread(side)
                           ? tr("Renders full-quality frames off the UI thread: the window stays responsive, and "
                                "the coarse frame shows until the full one is ready.")
                           : tr("Renders on the UI thread, inside VTK's render call: the window does not respond "
                                "until each of its frames is done.");
  time_[i]->setToolTip(hint);
  combo_[i]->setToolTip((side == Side::Left ? tr("The left view's mapper") : tr("The right view's mapper")) + "\n" + hint);
}

void ComparisonView::setMapper(Side side, const std::string& id) {
  SideSettings s = document_->session().sides[static_cast<std::size_t>(side)];
  if (!findMapper(id) || s.mapper == id) {
    return;
  }
  s.mapper = id;
  document_->setSide(static_cast<int>(side), s); // comes back through applyDocument
}

void ComparisonView::setLayout(ViewLayout layout) {
  scene_->setLayout(layout);
  rightHeader_->setVisible(layout == ViewLayout::SideBySide);
  emit layoutChanged(layout);
  render();
}

void ComparisonView::onVolumeChanged() {
  scene_->setInput(document_->volume().image);
  resetCamera();
}

void ComparisonView::resetCamera() {
  if (document_->hasVolume()) {
    placeCamera(*scene_, document_->volume(), CameraMove{});
  }
  render();
  emit cameraMoved();
}

void ComparisonView::orbit(double azimuthDeg, double elevationDeg) {
  vtkCamera* cam = scene_->camera();
  cam->Azimuth(azimuthDeg);
  cam->Elevation(elevationDeg);
  cam->OrthogonalizeViewUp();
  scene_->renderer(Side::Left)->ResetCameraClippingRange();
  render();
  emit cameraMoved();
}

void ComparisonView::zoom(double factor) {
  scene_->camera()->Zoom(factor);
  scene_->renderer(Side::Left)->ResetCameraClippingRange();
  render();
  emit cameraMoved();
}

void ComparisonView::pan(double dxFraction, double dyFraction) {
  vtkCamera* cam = scene_->camera();
  double fp[3], pos[3], up[3], right[3], dir[3];
  cam->GetFocalPoint(fp);
  cam->GetPosition(pos);
  cam->GetViewUp(up);
  cam->GetDirectionOfProjection(dir);
  right[0] = dir[1] * up[2] - dir[2] * up[1];
  right[1] = dir[2] * up[0] - dir[0] * up[2];
  right[2] = dir[0] * up[1] - dir[1] * up[0];
  const double height = 2.0 * cam->GetDistance() * std::tan(cam->GetViewAngle() * M_PI / 360.0);
  for (int i = 0; i < 3; ++i) {
    const double d = (dxFraction * right[i] + dyFraction * up[i]) * height;
    fp[i] += d;
    pos[i] += d;
  }
  cam->SetFocalPoint(fp);
  cam->SetPosition(pos);
  render();
  emit cameraMoved();
}

void ComparisonView::render() { viewport_->requestRender(); }

void ComparisonView::updateTimes() {
  const double ms[2] = {scene_->lastFrameMs(Side::Left), scene_->lastFrameMs(Side::Right)};
  for (int i = 0; i < 2; ++i) {
    time_[i]->setText(tr("%1 ms").arg(ms[i], 0, 'f', 1));
  }
  emit frameTimesChanged(ms[0], scene_->layout() == ViewLayout::SideBySide ? ms[1] : 0.0);
}

void ComparisonView::updateEmptyHints() {
  // Decided from the data (MinIpCoverage.h), for every mapper alike: a MinIP of the whole volume
  // whose faces hold only values the transfer function hides has a transparent minimum on every ray.
  const bool both = scene_->layout() == ViewLayout::SideBySide;
  const Session& session = document_->session();
  const QString what = isCtLike(document_->volume().info) ? tr("air") : tr("background");
  for (int i = 0; i < 2; ++i) {
    const SideSettings& s = session.sides[static_cast<std::size_t>(i)];
    const bool wholeMinIp = (i == 0 || both) && document_->hasVolume() && s.mode == core::RenderMode::MinIp &&
                            !session.slab.enabled;
    const bool empty = wholeMinIp && wholeVolumeMinIpIsEmpty(document_->faceHistogram(), session.tf(s.frontTransfer));
    if (empty) {
      emptyHint_[i]->setText(tr("MinIP of the whole volume sees only %1: the smallest value on every ray is one the "
                                "transfer function makes transparent. Use a slab (Cutting plane dock), or give "
                                "low values some opacity.")
                                 .arg(what));
    }
    emptyHint_[i]->setVisible(empty);
  }
  placeEmptyHints();
}

void ComparisonView::placeEmptyHints() {
  const bool both = scene_->layout() == ViewLayout::SideBySide;
  const int w = both ? viewport_->width() / 2 : viewport_->width();
  for (int i = 0; i < 2; ++i) {
    const int width = std::min(w - 24, 420);
    emptyHint_[i]->setFixedWidth(std::max(width, 80));
    emptyHint_[i]->adjustSize();
    const int x0 = (i == 1 && both ? w : 0) + (w - emptyHint_[i]->width()) / 2;
    emptyHint_[i]->move(x0, (viewport_->height() - emptyHint_[i]->height()) / 2);
  }
}

void ComparisonView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  placeEmptyHints();
}

bool ComparisonView::waitForFullFrames(int timeoutMs) {
  // Each round: the jobs under way finish, then a render shows them (and starts the full job
  // after a coarse one), until every side of ours shows the current frame (full at rest).
  constexpr int kRounds = 4;
  QElapsedTimer clock;
  clock.start();
  for (int round = 0; round < kRounds && !scene_->framesSettled(); ++round) {
    while (scene_->framesPending()) {
      if (clock.elapsed() > timeoutMs) return false;
      QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
      scene_->waitForFullFrames(0.01);
    }
    viewport_->requestRender();
    viewport_->grabFramebuffer(); // paints now: shows what the jobs computed
  }
  return scene_->framesSettled();
}

QImage ComparisonView::grab(ScreenshotScope scope) {
  QImage full = viewport_->grabFramebuffer();
  // A screenshot shows the full frame, not the coarse one our mapper shows while it computes.
  constexpr int kFullFrameTimeoutMs = 600000;
  if (!scene_->framesSettled()) {
    waitForFullFrames(kFullFrameTimeoutMs);
    full = viewport_->grabFramebuffer();
  }
  if (scope == ScreenshotScope::WholeView || scene_->layout() == ViewLayout::Single) {
    return full;
  }
  const int half = full.width() / 2;
  return scope == ScreenshotScope::LeftSide ? full.copy(0, 0, half, full.height())
                                            : full.copy(half, 0, full.width() - half, full.height());
}

} // namespace voxlab
