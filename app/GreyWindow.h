#pragma once
// What MIP, MinIP and the slicer show on first sight (issue 11, item 3): a grey ramp over a
// window taken from the data (projectionWindow), as in every DICOM viewer, instead of a
// composite preset whose opacity saturates a projection to white.
#include "TransferFunction.h"
#include "WindowLevel.h"
#include "core/RenderParams.h"

namespace voxlab {

struct VolumeInfo;

// The modes that show one value per pixel (the slicer's, the maximum's, the minimum's) and so
// read best as a grey window.
bool isWindowedMode(core::RenderMode mode);

// Black at the window's bottom to white at its top. Values below the window are transparent
// (MIP's empty rays and MinIP's air show the background); opacity rises to 1 over the first
// kOpacityRiseShare of the window so a value just above its bottom is not cut off hard.
// The data range is [lo, hi].
constexpr double kOpacityRiseShare = 0.05;
TransferFunction greyWindowTransfer(const WindowLevel& window, double lo, double hi);
// greyWindowTransfer over the data's projectionWindow.
TransferFunction greyWindowTransfer(const VolumeInfo& info);

} // namespace voxlab
