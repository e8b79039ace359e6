#pragma once
// What the 3D views draw over the volume (issue 11, item 5): in each side an orientation marker
// (an annotated cube in the lower right corner, turning with the camera, each face labelled with
// the patient direction it faces: R/L, A/P, S/I from the data's direction matrix, as the slice
// views label their edges) and a colour legend of the side's transfer function (colour and
// opacity over its value range, in HU for CT) along the right edge. Both are VTK props of the
// views' render window: they are drawn in the same render as the volume, so showing or hiding
// them repaints the frame our mapper already has and never asks it for a new one. View menu
// toggles (O, C) and a tool bar with the six standard view directions; the toggles persist
// (QSettings view/orientationMarker, view/colorLegend). Both live in renderers of their own over
// the sides (layer 1), so that they never change what our mapper's frames depend on.
#include <QObject>

#include <vtkSmartPointer.h>

#include "vtk/ComparisonScene.h"

class QMainWindow;
class QMenu;
class QRect;
class QToolBar;
class vtkAnnotatedCubeActor;
class vtkDiscretizableColorTransferFunction;
class vtkOrientationMarkerWidget;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkScalarBarActor;

namespace voxlab {

class ComparisonView;
class Document;

class ViewOverlays : public QObject {
  Q_OBJECT
public:
  // Shown when QSettings has no choice yet: true (a new user sees both). The UI test suite sets
  // false, so that the tests that measure the volume's pixels measure only the volume.
  static void setShownByDefault(bool shown);
  static bool shownByDefault();
  // persist: write the toggles to QSettings (not in screenshot mode).
  ViewOverlays(Document* document, ComparisonView* view, bool persist, QObject* parent = nullptr);
  ~ViewOverlays() override;

  void setMarkerShown(bool shown);
  bool markerShown() const { return markerShown_; }
  void setLegendShown(bool shown);
  bool legendShown() const { return legendShown_; }

  // View > Orientation Marker (O) and Colour Legend (C) after the menu's last entry, and a tool
  // bar with the six standard views (the View > Standard Views actions) and the two toggles.
  void addActions(QMenu* viewMenu, QMainWindow* window);
  QToolBar* toolBar() const { return toolBar_; }

  // For the tests: the VTK objects of a side and where the marker sits, in the viewport's
  // device pixels (top-left origin, as QImage counts).
  vtkScalarBarActor* legend(Side side) const;
  vtkAnnotatedCubeActor* cube(Side side) const;
  vtkOrientationMarkerWidget* marker(Side side) const;
  QRect markerRect(Side side) const;
  QRect legendRect(Side side) const;

  // Device pixels of the marker's square and of the gaps to the view's edges.
  static constexpr int kMarkerPx = 96;
  static constexpr int kMarginPx = 6;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void updateLabels();  // a new volume: the cube's faces from its direction matrix
  void updateLegends(); // the sides' transfer functions changed
  void place();         // after a resize or a layout change
  bool sideShown(Side side) const;
  // Where marker and legend go, in the viewport's device pixels.
  struct Placement {
    double width = 1, height = 1, sideWidth = 1; // the view, one side
    double marker = 0, margin = 0, legendWidth = 0, legendHeight = 0, legendBottom = 0;
  };
  Placement placement() const;

  Document* document_;
  ComparisonView* view_;
  bool persist_;
  bool markerShown_ = true;
  bool legendShown_ = true;
  QToolBar* toolBar_ = nullptr;
  struct SideOverlay {
    vtkSmartPointer<vtkOrientationMarkerWidget> marker;
    vtkSmartPointer<vtkAnnotatedCubeActor> cube;
    vtkSmartPointer<vtkScalarBarActor> legend;
    // The legend's own renderer over the side (layer 1, as the marker's): a prop in the side's
    // renderer would count in our mapper's frame key (props can end its rays), so showing or
    // moving the legend would cost a new full frame.
    vtkSmartPointer<vtkRenderer> overlay;
    vtkSmartPointer<vtkDiscretizableColorTransferFunction> colors;
    vtkSmartPointer<vtkPiecewiseFunction> opacity;
  };
  SideOverlay sides_[2];
};

} // namespace voxlab
