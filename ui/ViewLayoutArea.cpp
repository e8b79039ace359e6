#include "ViewLayoutArea.h"

#include "ComparisonView.h"
#include "Crosshair3D.h"
#include "Document.h"
#include "SliceCursor.h"
#include "SlicePanel.h"

#include <QAction>
#include <QActionGroup>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QSettings>
#include <QSplitter>
#include <QTimer>

namespace voxlab {
namespace {
constexpr int kRender3DDelayMs = 120; // after the last crosshair move (wheel runs, drags)
constexpr int kThreeDShare = 2, kSlicesShare = 1; // initial widths of the two parts
constexpr int kShareUnit = 1000;
const QString kTypicalReadout = QStringLiteral("crosshair voxel (255, 255, 99) · (-99.99, 999.99, -99.99) mm · -1000 HU");
const char* kArrangementKey = "view/arrangement";
const char* kSplitterKey = "view/sliceSplitter";
const char* kSliceSplitterKey = "view/sliceViews";

const char* arrangementId(ViewArrangement a) { return a == ViewArrangement::ThreeD ? "3d" : "3d-slices"; }
} // namespace

ViewLayoutArea::ViewLayoutArea(Document* document, ComparisonView* view, bool persist, QWidget* parent)
    : QWidget(parent), document_(document), view_(view), persist_(persist) {
  setObjectName("viewLayoutArea");
  cursor_ = new SliceCursor(this);
  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->setObjectName("viewSplitter");
  splitter_->setChildrenCollapsible(false);
  splitter_->addWidget(view_);
  slices_ = new SlicePanel(cursor_, splitter_);
  splitter_->addWidget(slices_);
  splitter_->setStretchFactor(0, kThreeDShare);
  splitter_->setStretchFactor(1, kSlicesShare);
  splitter_->setCollapsible(0, false);
  slices_->hide();
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter_);

  readout_ = new QLabel(this);
  readout_->setObjectName("sliceReadout");
  readout_->setToolTip(tr("The voxel under the mouse in a slice view (else the crosshair's): index, position, value"));
  // Left to the status bar to show and hide (a temporary message hides it); empty without slices.
  // Its text never widens the window: room for a typical line is set aside with the slices.
  readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);

  crosshair3D_ = std::make_unique<Crosshair3D>(view_->scene());
  render3D_ = new QTimer(this);
  render3D_->setSingleShot(true);
  render3D_->setInterval(kRender3DDelayMs);
  connect(render3D_, &QTimer::timeout, view_, &ComparisonView::render);

  connect(document_, &Document::volumeChanged, this, &ViewLayoutArea::onVolumeChanged);
  connect(cursor_, &SliceCursor::voxelChanged, this, &ViewLayoutArea::onCrosshairMoved);
  connect(slices_, &SlicePanel::hovered, this, &ViewLayoutArea::showReadout);
  if (document_->hasVolume()) onVolumeChanged();

  QSettings s;
  if (persist_) {
    for (const QVariant& v : s.value(kSplitterKey).toList()) splitSizes_ << v.toInt();
    slices_->splitter()->restoreState(s.value(kSliceSplitterKey).toByteArray());
  }
  setArrangement(persist_ && s.value(kArrangementKey).toString() == arrangementId(ViewArrangement::ThreeDAndSlices)
                     ? ViewArrangement::ThreeDAndSlices
                     : ViewArrangement::ThreeD);
  connect(splitter_, &QSplitter::splitterMoved, this, [this] {
    splitSizes_ = splitter_->sizes();
    save();
  });
  connect(slices_->splitter(), &QSplitter::splitterMoved, this, &ViewLayoutArea::save);
}

ViewLayoutArea::~ViewLayoutArea() = default;

void ViewLayoutArea::setArrangement(ViewArrangement arrangement) {
  const bool changed = arrangement != arrangement_;
  arrangement_ = arrangement;
  const bool slices = arrangement == ViewArrangement::ThreeDAndSlices;
  slices_->setVisible(slices);
  crosshair3D_->setVisible(slices && cursor_->hasVolume());
  readout_->setMinimumWidth(slices ? readout_->fontMetrics().horizontalAdvance(kTypicalReadout) : 0);
  if (slices) {
    // The widths the user left, else 2 : 1 (QSplitter scales them to its width).
    const bool remembered = splitSizes_.size() == 2 && splitSizes_[0] > 0 && splitSizes_[1] > 0;
    splitter_->setSizes(remembered ? splitSizes_ : QList<int>{kThreeDShare * kShareUnit, kSlicesShare * kShareUnit});
  }
  for (int i = 0; i < 2; ++i) {
    if (actions_[i]) actions_[i]->setChecked(i == static_cast<int>(arrangement));
  }
  showReadout(QString());
  view_->render();
  save();
  if (changed) emit arrangementChanged(arrangement);
}

void ViewLayoutArea::addLayoutMenu(QMenu* viewMenu) {
  QMenu* menu = viewMenu->addMenu(tr("&Layout"));
  menu->setObjectName("menuLayout");
  auto* group = new QActionGroup(this);
  const struct {
    ViewArrangement arrangement;
    QString text;
    const char* name;
  } items[2] = {{ViewArrangement::ThreeD, tr("&3D Side by Side"), "actionLayout3D"},
                {ViewArrangement::ThreeDAndSlices, tr("3D + Three &Slices"), "actionLayoutSlices"}};
  for (int i = 0; i < 2; ++i) {
    QAction* a = menu->addAction(items[i].text, this, [this, arr = items[i].arrangement] { setArrangement(arr); });
    a->setObjectName(items[i].name);
    a->setCheckable(true);
    a->setChecked(items[i].arrangement == arrangement_);
    group->addAction(a);
    actions_[i] = a;
  }
  menu->addSeparator();
  QAction* next = menu->addAction(tr("&Next Layout"), QKeySequence(tr("Ctrl+L")), this, [this] {
    setArrangement(arrangement_ == ViewArrangement::ThreeD ? ViewArrangement::ThreeDAndSlices : ViewArrangement::ThreeD);
  });
  next->setObjectName("actionNextLayout");
}

void ViewLayoutArea::onVolumeChanged() {
  const LoadedVolume& v = document_->volume();
  cursor_->setVolume(v.image, v.info);
  crosshair3D_->setVisible(arrangement_ == ViewArrangement::ThreeDAndSlices && cursor_->hasVolume());
}

void ViewLayoutArea::onCrosshairMoved() {
  crosshair3D_->update(*cursor_);
  showReadout(QString());
  if (crosshair3D_->visible()) render3D_->start();
}

void ViewLayoutArea::showReadout(const QString& hovered) {
  if (!cursor_->hasVolume() || arrangement_ != ViewArrangement::ThreeDAndSlices) {
    readout_->clear();
    return;
  }
  readout_->setText(!hovered.isEmpty() ? hovered : tr("crosshair %1").arg(cursor_->readout(cursor_->voxel())));
}

void ViewLayoutArea::save() const {
  if (!persist_) return;
  QSettings s;
  s.setValue(kArrangementKey, arrangementId(arrangement_));
  QVariantList sizes;
  for (int w : splitSizes_) sizes << w;
  s.setValue(kSplitterKey, sizes);
  s.setValue(kSliceSplitterKey, slices_->splitter()->saveState());
}

} // namespace voxlab
