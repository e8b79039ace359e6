#include "CropBoxWidget.h"

#include "ComparisonView.h"
#include "Document.h"
#include "SessionEdit.h"
#include "VtkViewport.h"

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace voxlab {
namespace {
// Amber, so that the box reads apart from the cutting plane's white outline.
constexpr double kOutlineColor[3] = {1.0, 0.72, 0.25};
// The thinnest box a drag may leave, as a fraction of the volume's extent: a box of zero
// thickness would crop everything away and could no longer be grabbed.
constexpr double kMinExtentFraction = 0.01;

bool sameBounds(const double a[6], const double b[6]) { return std::equal(a, a + 6, b); }
} // namespace

CropBoxWidget::CropBoxWidget(ComparisonView* view, Document* document, QUndoStack* undo, QObject* parent)
    : QObject(parent), view_(view), document_(document), undo_(undo) {
  using Callback = void (*)(vtkObject*, unsigned long, void*, void*);
  const Callback dragged[2] = {
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<CropBoxWidget*>(self)->onDrag(0); },
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<CropBoxWidget*>(self)->onDrag(1); }};
  for (int i = 0; i < 2; ++i) {
    vtkSmartPointer<vtkBoxRepresentation>& rep = rep_[i];
    rep = vtkSmartPointer<vtkBoxRepresentation>::New();
    rep->SetPlaceFactor(1.0); // the box is exactly the crop, not VTK's default 0.5 margin
    rep->GetOutlineProperty()->SetColor(kOutlineColor[0], kOutlineColor[1], kOutlineColor[2]);
    rep->SetRenderer(view_->scene().renderer(static_cast<Side>(i)));
    widget_[i] = vtkSmartPointer<vtkBoxWidget2>::New();
    widget_[i]->SetInteractor(view_->viewport()->interactor());
    widget_[i]->SetCurrentRenderer(view_->scene().renderer(static_cast<Side>(i))); // picks only in its view
    widget_[i]->SetRepresentation(rep);
    widget_[i]->RotationEnabledOff(); // cropping planes are axis-aligned
    widget_[i]->KeyPressActivationOff(); // VTK's 'i' would toggle the box behind the menu's back

    auto start = vtkSmartPointer<vtkCallbackCommand>::New();
    start->SetClientData(this);
    start->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      auto* w = static_cast<CropBoxWidget*>(self);
      w->dragKey_ = nextMergeKey();
      w->view_->setInteracting(true); // coarse frames while the box moves
    });
    auto drag = vtkSmartPointer<vtkCallbackCommand>::New();
    drag->SetClientData(this);
    drag->SetCallback(dragged[i]);
    auto end = vtkSmartPointer<vtkCallbackCommand>::New();
    end->SetClientData(this);
    end->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      auto* w = static_cast<CropBoxWidget*>(self);
      w->dragKey_ = -1;
      w->view_->setInteracting(false);
      w->follow(); // a box dragged past the volume snaps back to the crop it set
    });
    widget_[i]->AddObserver(vtkCommand::StartInteractionEvent, start);
    widget_[i]->AddObserver(vtkCommand::InteractionEvent, drag);
    widget_[i]->AddObserver(vtkCommand::EndInteractionEvent, end);
  }
  connect(document_, &Document::volumeChanged, this, &CropBoxWidget::follow);
  connect(document_, &Document::propertyChanged, this, &CropBoxWidget::follow);
  connect(view_, &ComparisonView::layoutChanged, this, &CropBoxWidget::follow);
}

CropBoxWidget::~CropBoxWidget() {
  for (auto& w : widget_) {
    w->Off();
    w->RemoveAllObservers();
  }
}

vtkBoxWidget2* CropBoxWidget::widget(Side side) const { return widget_[static_cast<int>(side)]; }
vtkBoxRepresentation* CropBoxWidget::representation(Side side) const { return rep_[static_cast<int>(side)]; }

void CropBoxWidget::setCropping(bool on) {
  if (!document_->hasVolume() || document_->session().crop.enabled == on) return;
  pushSessionEdit(undo_, document_, SessionPart::Crop, on ? tr("Crop on") : tr("Crop off"),
                  [&](Session& s) { s.crop.enabled = on; });
}

void CropBoxWidget::reset() {
  if (!document_->hasVolume()) return;
  double b[6];
  document_->volumeBounds(b);
  if (sameBounds(b, document_->session().crop.bounds)) return;
  pushSessionEdit(undo_, document_, SessionPart::Crop, tr("Reset crop"), [&](Session& s) { s.crop.reset(b); });
}

void CropBoxWidget::place(int side, const double bounds[6]) {
  vtkNew<vtkPolyData> box;
  rep_[side]->GetPolyData(box);
  double now[6];
  box->GetBounds(now);
  if (sameBounds(now, bounds)) return;
  double b[6];
  std::copy(bounds, bounds + 6, b);
  rep_[side]->PlaceWidget(b);
}

void CropBoxWidget::follow() {
  const CropBox& crop = document_->session().crop;
  const bool on = document_->hasVolume() && crop.enabled;
  bool changed = false;
  for (int i = 0; i < 2; ++i) {
    // Every mapper crops (VTK's natively), so the box is in each view that is shown.
    const bool shown = on && (i == 0 || view_->layout() == ViewLayout::SideBySide);
    if (shown && dragKey_ < 0) place(i, crop.bounds);
    if (shown != (widget_[i]->GetEnabled() != 0)) {
      widget_[i]->SetEnabled(shown ? 1 : 0);
      changed = true;
    }
  }
  if (changed) view_->render();
  if (on != cropping_) {
    cropping_ = on;
    emit croppingChanged(on);
  }
}

void CropBoxWidget::onDrag(int side) {
  vtkNew<vtkPolyData> box;
  rep_[side]->GetPolyData(box);
  double b[6], volume[6];
  box->GetBounds(b);
  document_->volumeBounds(volume);
  // The crop stays within the volume and keeps a grabbable thickness.
  for (int a = 0; a < 3; ++a) {
    const double lo = volume[2 * a], hi = volume[2 * a + 1];
    b[2 * a] = std::clamp(b[2 * a], lo, hi);
    b[2 * a + 1] = std::clamp(b[2 * a + 1], lo, hi);
    if (hi > lo && b[2 * a + 1] - b[2 * a] < kMinExtentFraction * (hi - lo)) return;
  }
  pushSessionEdit(undo_, document_, SessionPart::Crop, tr("Move crop box"),
                  [&](Session& s) { std::copy(b, b + 6, s.crop.bounds); }, dragKey_);
  place(1 - side, b); // the other view's box shows the crop as it moves
}

} // namespace voxlab
