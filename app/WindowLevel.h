#pragma once
// Window/level of the slice views, without Qt: the default window of a volume, the change a
// right-drag makes (as in DICOM viewers: horizontal = width, vertical = level), the named CT
// windows and when a volume counts as CT (its values are Hounsfield units).
#include <cstddef>
#include <string>
#include <vector>

namespace voxlab {

struct VolumeInfo;

struct WindowLevel {
  double width = 1.0; // values from level - width/2 (black) to level + width/2 (white)
  double level = 0.5;
  bool operator==(const WindowLevel& o) const { return width == o.width && level == o.level; }
};

// CT-like: the values reach below kCtAirBelow (air is -1000 HU) and the data is signed 16-bit or
// the file says CT. Its values are then shown as HU and the CT windows are offered.
constexpr double kCtAirBelow = -500.0;
bool isCtLike(const VolumeInfo& info);

struct NamedWindow {
  std::string id, label;
  WindowLevel window;
};
// Soft tissue (400/40), bone (1800/400), lung (1500/-600), brain (80/40), in HU.
const std::vector<NamedWindow>& ctWindows();

// The window a volume opens with: the file's own window when it has one, else for CT the
// soft-tissue window, else the values between the 1st and the 99th percentile of the histogram
// (the full range when the histogram is empty), clamped as clampWindow does.
constexpr double kLowPercentile = 0.01, kHighPercentile = 0.99;
WindowLevel defaultWindow(const VolumeInfo& info);

// The value below which `fraction` of the histogram's counts lie, linear within a bin; with
// `firstBin`, of the counts from that bin on (the bins below it are left out).
double histogramPercentile(const VolumeInfo& info, double fraction, std::size_t firstBin = 0);

// The window MIP, MinIP and the slicer open with (issue 11, item 3): the file's own window when
// it has one, else the values between the kProjectionLowPercentile and kProjectionHighPercentile
// of the voxels that are not background, so that a MIP of a head CT is not white where any
// bone lies. Background: for CT-like data the bins below kCtAirBelow (air), otherwise the lowest
// bin when it holds more than kBackgroundShare of the voxels (zero padding around the object).
// Clamped as clampWindow does; the full range when nothing is left.
constexpr double kProjectionLowPercentile = 0.01, kProjectionHighPercentile = 0.995;
constexpr double kBackgroundShare = 0.2;
WindowLevel projectionWindow(const VolumeInfo& info);
// The first histogram bin projectionWindow counts (the background's bins lie below it).
std::size_t firstForegroundBin(const VolumeInfo& info);

// Width at least kMinWidthShare of the data range (never 0) and at most twice the range; level
// within half a range of the data. lo == hi is treated as a range of 1.
constexpr double kMinWidthShare = 1e-3;
WindowLevel clampWindow(const WindowLevel& w, double lo, double hi);

// A right-drag from `start`: dx pixels to the right widen the window and dyUp pixels upwards
// raise the level, each by (hi - lo) / kDragPixelsPerRange per pixel (VTK's image style has the
// same directions); clamped.
constexpr double kDragPixelsPerRange = 1000.0;
WindowLevel dragWindow(const WindowLevel& start, double dx, double dyUp, double lo, double hi);

} // namespace voxlab
