#pragma once
// Whether a MinIP of the whole volume can show anything (issue 11, item 3), decided from the
// data, not from pixels: every ray through the volume enters and leaves through its faces, so
// its minimum is at most the smaller of the two face values. Where that is a value the transfer
// function makes transparent (the air around a CT) for (nearly) every line through the volume,
// the MinIP is blank, whatever the mapper. The lines looked at are those parallel to the three
// axes (the standard views); an oblique ray behaves like its neighbours among them.
#include "TransferFunction.h"
#include "core/Histogram.h"

class vtkImageData;

namespace voxlab {

// Opacity below which a value counts as transparent.
constexpr double kTransparentOpacity = 0.01;
// A MinIP counts as empty when at most this share of the lines could show (the rest find a
// transparent minimum).
constexpr double kMaxVisibleFaceShare = 0.1;

// For every line of voxels parallel to an axis, the smaller of its two end (face) values, as a
// histogram over [lo, hi] (first component): nx*ny + ny*nz + nx*nz entries.
core::Histogram faceHistogram(vtkImageData* image, double lo, double hi, int bins = 256);

// The lowest value from which the function is visible (opacity above kTransparentOpacity);
// +infinity when it is transparent everywhere.
double lowestVisibleValue(const TransferFunction& tf);

// The share of lines whose smaller end value is not below the lowest visible value (a bin counts
// when any of it is): those are the rays whose minimum may show. 0 for an empty histogram.
double visibleFaceShare(const core::Histogram& faces, const TransferFunction& tf);

// True when a MinIP of the whole volume with this function is (near) blank.
bool wholeVolumeMinIpIsEmpty(const core::Histogram& faces, const TransferFunction& tf);

} // namespace voxlab
