#pragma once
// The cutting plane drawn as vtkImplicitPlaneWidget2 in each 3D view whose mapper honours the
// plane (the catalogue's cutPlane; the right view only side by side): drag the plane to move it
// along its normal, drag the arrow to tilt it. Both follow the document (dock edits, undo) and
// push their drags as undoable plane edits, one step per drag, at interactive quality.
#include <QObject>

#include <vtkSmartPointer.h>

#include "vtk/ComparisonScene.h"

class QUndoStack;
class vtkImplicitPlaneRepresentation;
class vtkImplicitPlaneWidget2;

namespace voxlab {

class ComparisonView;
class Document;

class CutPlaneWidget : public QObject {
  Q_OBJECT
public:
  CutPlaneWidget(ComparisonView* view, Document* document, QUndoStack* undo, QObject* parent = nullptr);
  ~CutPlaneWidget() override;

  // The user's choice (View > Plane Widget); the widget shows only while the plane is on too.
  void setShown(bool shown);
  bool shown() const { return shown_; }
  vtkImplicitPlaneWidget2* widget(Side side = Side::Left) const;

private:
  void place();    // fits the widget to the volume's bounds
  void follow();   // document -> widget
  void onDrag(int side); // widget -> document
  void volumeCentre(double c[3]) const;

  ComparisonView* view_;
  Document* document_;
  QUndoStack* undo_;
  vtkSmartPointer<vtkImplicitPlaneRepresentation> rep_[2]; // left, right view
  vtkSmartPointer<vtkImplicitPlaneWidget2> widget_[2];
  bool shown_ = true;
  int dragKey_ = -1;
};

} // namespace voxlab
