#include "CutPlaneWidget.h"

#include "ComparisonView.h"
#include "Document.h"
#include "SessionEdit.h"
#include "VtkViewport.h"
#include "vtk/MapperCatalog.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkImageData.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace voxlab {
namespace {
constexpr double kPlaneOpacity = 0.12; // the plane itself stays faint over the volume
}

CutPlaneWidget::CutPlaneWidget(ComparisonView* view, Document* document, QUndoStack* undo, QObject* parent)
    : QObject(parent), view_(view), document_(document), undo_(undo) {
  using Callback = void (*)(vtkObject*, unsigned long, void*, void*);
  const Callback dragged[2] = {
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<CutPlaneWidget*>(self)->onDrag(0); },
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<CutPlaneWidget*>(self)->onDrag(1); }};
  for (int i = 0; i < 2; ++i) {
    vtkSmartPointer<vtkImplicitPlaneRepresentation>& rep = rep_[i];
    rep = vtkSmartPointer<vtkImplicitPlaneRepresentation>::New();
    rep->SetPlaceFactor(1.0);
    rep->OutlineTranslationOff(); // the outline is the volume's box: it must not move
    rep->ScaleEnabledOff();
    rep->SetConstrainToWidgetBounds(1);
    rep->GetPlaneProperty()->SetOpacity(kPlaneOpacity);
    rep->GetSelectedPlaneProperty()->SetOpacity(2 * kPlaneOpacity);
    widget_[i] = vtkSmartPointer<vtkImplicitPlaneWidget2>::New();
    widget_[i]->SetInteractor(view_->viewport()->interactor());
    widget_[i]->SetCurrentRenderer(view_->scene().renderer(static_cast<Side>(i))); // picks only in its view
    widget_[i]->SetRepresentation(rep);

    auto start = vtkSmartPointer<vtkCallbackCommand>::New();
    start->SetClientData(this);
    start->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      auto* w = static_cast<CutPlaneWidget*>(self);
      w->dragKey_ = nextMergeKey();
      w->view_->setInteracting(true);
    });
    auto drag = vtkSmartPointer<vtkCallbackCommand>::New();
    drag->SetClientData(this);
    drag->SetCallback(dragged[i]);
    auto end = vtkSmartPointer<vtkCallbackCommand>::New();
    end->SetClientData(this);
    end->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      auto* w = static_cast<CutPlaneWidget*>(self);
      w->dragKey_ = -1;
      w->view_->setInteracting(false);
      w->follow(); // the other view's widget catches up with the drag
    });
    widget_[i]->AddObserver(vtkCommand::StartInteractionEvent, start);
    widget_[i]->AddObserver(vtkCommand::InteractionEvent, drag);
    widget_[i]->AddObserver(vtkCommand::EndInteractionEvent, end);
  }

  connect(document_, &Document::volumeChanged, this, &CutPlaneWidget::place);
  connect(document_, &Document::propertyChanged, this, &CutPlaneWidget::follow);
  connect(view_, &ComparisonView::layoutChanged, this, &CutPlaneWidget::follow);
}

CutPlaneWidget::~CutPlaneWidget() {
  for (auto& w : widget_) {
    w->Off();
    w->RemoveAllObservers();
  }
}

vtkImplicitPlaneWidget2* CutPlaneWidget::widget(Side side) const { return widget_[static_cast<int>(side)]; }

void CutPlaneWidget::setShown(bool shown) {
  shown_ = shown;
  follow();
}

void CutPlaneWidget::volumeCentre(double c[3]) const {
  const VolumeInfo& i = document_->volume().info;
  for (int a = 0; a < 3; ++a) c[a] = i.origin[a] + 0.5 * (i.dims[a] - 1) * i.spacing[a];
}

void CutPlaneWidget::place() {
  if (!document_->hasVolume()) return;
  double bounds[6];
  document_->volume().image->GetBounds(bounds);
  for (auto& rep : rep_) rep->PlaceWidget(bounds);
  follow();
}

void CutPlaneWidget::follow() {
  const bool plane = shown_ && document_->hasVolume() && document_->session().plane.enabled;
  const bool slab = shown_ && document_->hasVolume() && document_->session().slab.enabled; // every mapper clips
  bool changed = false;
  for (int i = 0; i < 2; ++i) {
    // Only where the plane cuts: a VTK mapper's view would show a plane that does nothing.
    const MapperEntry* mapper = findMapper(document_->session().sides[static_cast<std::size_t>(i)].mapper);
    const bool on = ((plane && mapper && mapper->cutPlane) || slab) && (i == 0 || view_->layout() == ViewLayout::SideBySide);
    if (on && dragKey_ < 0) {
      const CutPlaneSettings& p = document_->session().plane;
      double c[3];
      volumeCentre(c);
      rep_[i]->SetNormal(p.normal[0], p.normal[1], p.normal[2]);
      rep_[i]->SetOrigin(c[0] + p.offset * p.normal[0], c[1] + p.offset * p.normal[1], c[2] + p.offset * p.normal[2]);
    }
    if (on != (widget_[i]->GetEnabled() != 0)) {
      widget_[i]->SetEnabled(on ? 1 : 0);
      changed = true;
    }
  }
  if (changed) view_->render();
}

void CutPlaneWidget::onDrag(int side) {
  double n[3], o[3], c[3];
  rep_[side]->GetNormal(n);
  rep_[side]->GetOrigin(o);
  volumeCentre(c);
  CutPlaneSettings plane = document_->session().plane;
  if (!plane.setNormal(n[0], n[1], n[2])) return;
  plane.offset = (o[0] - c[0]) * plane.normal[0] + (o[1] - c[1]) * plane.normal[1] + (o[2] - c[2]) * plane.normal[2];
  pushSessionEdit(undo_, document_, SessionPart::Plane, tr("Move cutting plane"),
                  [&](Session& s) { s.plane = plane; }, dragKey_);
  // The other view's widget shows the plane as it moves.
  const int other = 1 - side;
  rep_[other]->SetNormal(plane.normal[0], plane.normal[1], plane.normal[2]);
  rep_[other]->SetOrigin(c[0] + plane.offset * plane.normal[0], c[1] + plane.offset * plane.normal[1],
                         c[2] + plane.offset * plane.normal[2]);
}

} // namespace voxlab
