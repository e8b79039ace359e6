#include "CutPlaneWidget.h"

#include "ComparisonView.h"
#include "Document.h"
#include "SessionEdit.h"
#include "VtkViewport.h"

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
  rep_ = vtkSmartPointer<vtkImplicitPlaneRepresentation>::New();
  rep_->SetPlaceFactor(1.0);
  rep_->OutlineTranslationOff(); // the outline is the volume's box: it must not move
  rep_->ScaleEnabledOff();
  rep_->SetConstrainToWidgetBounds(1);
  rep_->GetPlaneProperty()->SetOpacity(kPlaneOpacity);
  rep_->GetSelectedPlaneProperty()->SetOpacity(2 * kPlaneOpacity);
  widget_ = vtkSmartPointer<vtkImplicitPlaneWidget2>::New();
  widget_->SetInteractor(view_->viewport()->interactor());
  widget_->SetCurrentRenderer(view_->scene().renderer(Side::Left));
  widget_->SetRepresentation(rep_);

  auto start = vtkSmartPointer<vtkCallbackCommand>::New();
  start->SetClientData(this);
  start->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* w = static_cast<CutPlaneWidget*>(self);
    w->dragKey_ = nextMergeKey();
    w->view_->setInteracting(true);
  });
  auto drag = vtkSmartPointer<vtkCallbackCommand>::New();
  drag->SetClientData(this);
  drag->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<CutPlaneWidget*>(self)->onDrag(); });
  auto end = vtkSmartPointer<vtkCallbackCommand>::New();
  end->SetClientData(this);
  end->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* w = static_cast<CutPlaneWidget*>(self);
    w->dragKey_ = -1;
    w->view_->setInteracting(false);
  });
  widget_->AddObserver(vtkCommand::StartInteractionEvent, start);
  widget_->AddObserver(vtkCommand::InteractionEvent, drag);
  widget_->AddObserver(vtkCommand::EndInteractionEvent, end);

  connect(document_, &Document::volumeChanged, this, &CutPlaneWidget::place);
  connect(document_, &Document::propertyChanged, this, &CutPlaneWidget::follow);
}

CutPlaneWidget::~CutPlaneWidget() {
  widget_->Off();
  widget_->RemoveAllObservers();
}

vtkImplicitPlaneWidget2* CutPlaneWidget::widget() const { return widget_; }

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
  rep_->PlaceWidget(bounds);
  follow();
}

void CutPlaneWidget::follow() {
  const bool on = shown_ && document_->hasVolume() && document_->session().plane.enabled;
  if (on && dragKey_ < 0) {
    const CutPlaneSettings& p = document_->session().plane;
    double c[3];
    volumeCentre(c);
    rep_->SetNormal(p.normal[0], p.normal[1], p.normal[2]);
    rep_->SetOrigin(c[0] + p.offset * p.normal[0], c[1] + p.offset * p.normal[1], c[2] + p.offset * p.normal[2]);
  }
  if (on != (widget_->GetEnabled() != 0)) {
    widget_->SetEnabled(on ? 1 : 0);
    view_->render();
  }
}

void CutPlaneWidget::onDrag() {
  double n[3], o[3], c[3];
  rep_->GetNormal(n);
  rep_->GetOrigin(o);
  volumeCentre(c);
  CutPlaneSettings plane = document_->session().plane;
  if (!plane.setNormal(n[0], n[1], n[2])) return;
  plane.offset = (o[0] - c[0]) * plane.normal[0] + (o[1] - c[1]) * plane.normal[1] + (o[2] - c[2]) * plane.normal[2];
  pushSessionEdit(undo_, document_, SessionPart::Plane, tr("Move cutting plane"),
                  [&](Session& s) { s.plane = plane; }, dragKey_);
}

} // namespace voxlab
