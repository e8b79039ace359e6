#pragma once
// Whether a MinIP of the whole volume can show anything (issue 11, item 3), decided from the
// data, not from pixels: every ray through the volume enters and leaves through its faces, so
// its minimum is at most the values there. Where the faces hold values the transfer function
// makes transparent (the air around a CT), the minimum along every ray is transparent too and
// the MinIP is blank, whatever the mapper or the view direction.
#include "TransferFunction.h"
#include "core/Histogram.h"

class vtkImageData;

namespace voxlab {

// Opacity below which a value counts as transparent.
constexpr double kTransparentOpacity = 0.01;
// A MinIP counts as empty when at most this share of the face voxels could show (rays through
// the rest find a transparent minimum): e.g. the cut through the neck at the bottom of a head CT.
constexpr double kMaxVisibleFaceShare = 0.1;

// The values on the volume's six faces as a histogram over [lo, hi] (first component).
core::Histogram faceHistogram(vtkImageData* image, double lo, double hi, int bins = 256);

// The lowest value from which the function is visible (opacity above kTransparentOpacity);
// +infinity when it is transparent everywhere.
double lowestVisibleValue(const TransferFunction& tf);

// The share of face voxels whose value is not below the lowest visible value (a bin counts when
// any of it is): those are the rays whose minimum may show. 0 for an empty histogram.
double visibleFaceShare(const core::Histogram& faces, const TransferFunction& tf);

// True when a MinIP of the whole volume with this function is (near) blank.
bool wholeVolumeMinIpIsEmpty(const core::Histogram& faces, const TransferFunction& tf);

} // namespace voxlab
