#pragma once
// One slice view (axial, coronal or sagittal) of the SliceCursor's volume: a vtkImageSlice with
// a vtkImageSliceMapper in its own VtkViewport, the crosshair through the cursor voxel, the
// orientation letters at its edges and its slice and window in the corners. The mouse and keys
// are the slice view's own, not VTK's trackball: left click or drag moves the crosshair, the
// wheel and Page Up / Page Down step the slice, right drag sets window (horizontal) and level
// (vertical).
#include "VtkViewport.h"

#include "SliceGeometry.h"
#include "WindowLevel.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkCamera;
class vtkCornerAnnotation;
class vtkImageSlice;
class vtkImageSliceMapper;
class vtkPoints;
class vtkRenderer;

namespace voxlab {

class SliceCursor;

class SliceView : public VtkViewport {
  Q_OBJECT
public:
  SliceView(SliceOrientation orientation, SliceCursor* cursor, QWidget* parent = nullptr);
  ~SliceView() override;

  SliceOrientation orientation() const { return orientation_; }
  // How the view maps its pixels (widget coordinates) to world positions now.
  SliceScreen screen() const;
  int sliceIndex() const; // the index the view shows along its slice axis
  vtkCamera* camera() const;
  // The text VTK draws at a vtkCornerAnnotation position (0 lower left … 3 upper right, 4 lower
  // edge, 5 right edge, 6 left edge, 7 upper edge).
  QString annotation(int position) const;
  // Where the crosshair's two lines cross, in world coordinates.
  Vec3 crosshairCentre() const;
  // What VTK is told to draw: the mapper's slice number (in extent coordinates) and the image
  // property's window.
  int shownSlice() const;
  WindowLevel shownWindow() const;

signals:
  // The readout of the voxel under the mouse; empty when the mouse left the view.
  void hovered(const QString& readout);

protected:
  bool event(QEvent* event) override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  void onVolumeChanged();
  void onVoxelChanged();
  void onWindowChanged();
  void placeCamera();
  void updateCrosshair();
  void updateText();
  Index3 voxelAt(const QPointF& pos) const;
  void moveCrosshairTo(const QPointF& pos);

  SliceOrientation orientation_;
  SliceCursor* cursor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkImageSliceMapper> mapper_;
  vtkSmartPointer<vtkImageSlice> slice_;
  vtkSmartPointer<vtkPoints> crosshairPoints_;
  vtkSmartPointer<vtkActor> crosshair_;
  vtkSmartPointer<vtkCornerAnnotation> text_;
  bool movingCrosshair_ = false;
  bool windowing_ = false;
  QPointF windowStart_;
  WindowLevel windowAtStart_;
  int wheelRemainder_ = 0; // angle delta not yet a whole step (high-resolution wheels)
};

} // namespace voxlab
