#pragma once
// The axial, coronal and sagittal views of one SliceCursor, stacked in a splitter, under a small
// window/level bar: width and level as numbers, and for CT the named windows (soft tissue, bone,
// lung, brain). The window also follows a right-drag in any slice view.
#include <QWidget>

#include <array>

#include "SliceGeometry.h"

class QComboBox;
class QDoubleSpinBox;
class QSplitter;

namespace voxlab {

class SliceCursor;
class SliceView;

class SlicePanel : public QWidget {
  Q_OBJECT
public:
  explicit SlicePanel(SliceCursor* cursor, QWidget* parent = nullptr);

  SliceView* view(SliceOrientation o) const;
  QSplitter* splitter() const { return splitter_; }

signals:
  // The readout of the voxel under the mouse in any view; empty when the mouse left them.
  void hovered(const QString& readout);

private:
  void onVolumeChanged();
  void showWindow();         // the spin boxes follow the cursor's window
  void applyPreset(int index);

  SliceCursor* cursor_;
  std::array<SliceView*, 3> views_{};
  QSplitter* splitter_;
  QDoubleSpinBox* width_;
  QDoubleSpinBox* level_;
  QComboBox* preset_;
};

} // namespace voxlab
