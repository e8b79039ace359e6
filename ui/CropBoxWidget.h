#pragma once
// The crop box (issue 11, item 6) drawn as a vtkBoxWidget2 in each 3D view: drag a face's handle
// to move that face, the centre handle to move the box. Both views' boxes follow the document
// (Session::crop: undo, sessions, View > Reset Crop) and push their drags as undoable crop edits,
// one step per drag, with the view at interactive quality (our mapper's coarse frames) while the
// box moves. The crop itself is vtkVolumeMapper's cropping (sub-volume) on both sides' mappers.
#include <QObject>

#include <vtkSmartPointer.h>

#include "vtk/ComparisonScene.h"

class QUndoStack;
class vtkBoxRepresentation;
class vtkBoxWidget2;

namespace voxlab {

class ComparisonView;
class Document;

class CropBoxWidget : public QObject {
  Q_OBJECT
public:
  CropBoxWidget(ComparisonView* view, Document* document, QUndoStack* undo, QObject* parent = nullptr);
  ~CropBoxWidget() override;

  // Crops (and shows the boxes) or not, as one undoable edit; the box keeps its bounds.
  void setCropping(bool on);
  // The box back to the volume's bounds (undoable).
  void reset();
  vtkBoxWidget2* widget(Side side = Side::Left) const;
  vtkBoxRepresentation* representation(Side side = Side::Left) const;

signals:
  void croppingChanged(bool on); // the document's crop was turned on or off (menu check state)

private:
  void follow();         // document -> widgets
  void onDrag(int side); // widget -> document
  void place(int side, const double bounds[6]);

  ComparisonView* view_;
  Document* document_;
  QUndoStack* undo_;
  vtkSmartPointer<vtkBoxRepresentation> rep_[2]; // left, right view
  vtkSmartPointer<vtkBoxWidget2> widget_[2];
  bool cropping_ = false;
  int dragKey_ = -1;
};

} // namespace voxlab
