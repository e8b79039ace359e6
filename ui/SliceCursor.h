#pragma once
// What the three slice views share: the volume they show, the crosshair voxel (the slice each
// view shows is the crosshair's coordinate along its axis) and the window/level. The views and
// the 3D cursor bind to its signals; the geometry and the window arithmetic live in app/.
#include <QObject>
#include <QString>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include "SliceGeometry.h"
#include "VolumeInfo.h"
#include "WindowLevel.h"

namespace voxlab {

class SliceCursor : public QObject {
  Q_OBJECT
public:
  explicit SliceCursor(QObject* parent = nullptr);
  ~SliceCursor() override;

  // A new volume: the crosshair at its centre voxel, its default window.
  void setVolume(vtkImageData* image, const VolumeInfo& info);
  vtkImageData* image() const { return image_; }
  bool hasVolume() const { return image_ != nullptr; }
  const SliceGeometry& geometry() const { return geometry_; }
  const VolumeInfo& info() const { return info_; }
  bool hounsfield() const { return hounsfield_; }

  const Index3& voxel() const { return voxel_; }
  void setVoxel(const Index3& ijk); // clamped into the volume
  void stepSlice(SliceOrientation o, int steps);

  const WindowLevel& window() const { return window_; }
  void setWindow(const WindowLevel& w); // clamped to the data (clampWindow)
  WindowLevel defaultWindowOfVolume() const { return defaultWindow(info_); }

  // The status-bar line for a voxel (formatReadout).
  QString readout(const Index3& ijk) const;

signals:
  void volumeChanged();
  void voxelChanged();
  void windowChanged();

private:
  vtkSmartPointer<vtkImageData> image_;
  VolumeInfo info_;
  SliceGeometry geometry_;
  Index3 voxel_{0, 0, 0};
  WindowLevel window_;
  bool hounsfield_ = false;
};

} // namespace voxlab
