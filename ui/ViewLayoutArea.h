#pragma once
// The main window's central area and its layouts (View > Layout, Ctrl+L cycles them): "3D side
// by side", the ComparisonView alone as it always was, and "3D + three slices", the
// ComparisonView beside the axial, coronal and sagittal SlicePanel, with the slices' crosshair
// drawn in the 3D views too. Which layout, and the splitter between them, persist (QSettings
// view/arrangement, view/sliceSplitter, view/sliceViews). The status-bar readout of the value under the cursor is
// its readout() label.
#include <QList>
#include <QWidget>

#include <memory>

class QAction;
class QLabel;
class QMenu;
class QSplitter;
class QTimer;

namespace voxlab {

class ComparisonView;
class Crosshair3D;
class Document;
class SliceCursor;
class SlicePanel;

enum class ViewArrangement { ThreeD, ThreeDAndSlices };

class ViewLayoutArea : public QWidget {
  Q_OBJECT
public:
  // `persist`: remember the layout in QSettings (off for scripted screenshot runs). The view is
  // reparented into the area.
  ViewLayoutArea(Document* document, ComparisonView* view, bool persist, QWidget* parent = nullptr);
  ~ViewLayoutArea() override;

  void setArrangement(ViewArrangement arrangement);
  ViewArrangement arrangement() const { return arrangement_; }
  // View > Layout: both layouts (checkable) and Next Layout (Ctrl+L).
  void addLayoutMenu(QMenu* viewMenu);
  QLabel* readout() const { return readout_; } // for the status bar; empty without the slices

  SliceCursor* cursor() const { return cursor_; }
  SlicePanel* slices() const { return slices_; }
  const Crosshair3D& crosshair3D() const { return *crosshair3D_; }

signals:
  void arrangementChanged(voxlab::ViewArrangement arrangement);

private:
  void onVolumeChanged();
  void onCrosshairMoved();
  void showReadout(const QString& hovered);
  void save() const;

  Document* document_;
  ComparisonView* view_;
  bool persist_;
  SliceCursor* cursor_;
  SlicePanel* slices_;
  QSplitter* splitter_;
  QList<int> splitSizes_; // the 3D and slice widths the user dragged the splitter to
  QLabel* readout_;
  QTimer* render3D_; // the 3D views re-render once after a run of crosshair moves
  std::unique_ptr<Crosshair3D> crosshair3D_;
  QAction* actions_[2] = {nullptr, nullptr};
  ViewArrangement arrangement_ = ViewArrangement::ThreeD;
};

} // namespace voxlab
