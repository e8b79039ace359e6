#include "SliceCursor.h"

#include "VoxelReadout.h"

#include <vtkImageData.h>

namespace voxlab {

SliceCursor::SliceCursor(QObject* parent) : QObject(parent) {}
SliceCursor::~SliceCursor() = default;

void SliceCursor::setVolume(vtkImageData* image, const VolumeInfo& info) {
  image_ = image;
  info_ = info;
  geometry_ = sliceGeometryOf(image);
  hounsfield_ = isCtLike(info);
  const Index3& d = geometry_.dims();
  voxel_ = {(d[0] - 1) / 2, (d[1] - 1) / 2, (d[2] - 1) / 2};
  window_ = defaultWindow(info);
  emit volumeChanged();
  emit voxelChanged();
  emit windowChanged();
}

void SliceCursor::setVoxel(const Index3& ijk) {
  const Index3 c = geometry_.clamp(ijk);
  if (c == voxel_) return;
  voxel_ = c;
  emit voxelChanged();
}

void SliceCursor::stepSlice(SliceOrientation o, int steps) { setVoxel(geometry_.stepSlice(o, voxel_, steps)); }

void SliceCursor::setWindow(const WindowLevel& w) {
  const WindowLevel c = clampWindow(w, info_.range[0], info_.range[1]);
  if (c == window_) return;
  window_ = c;
  emit windowChanged();
}

QString SliceCursor::readout(const Index3& ijk) const {
  if (!image_) return {};
  return QString::fromStdString(formatReadout(readVoxel(image_, geometry_, ijk, hounsfield_)));
}

} // namespace voxlab
