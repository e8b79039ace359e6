#include "GreyWindow.h"

#include "VolumeInfo.h"

namespace voxlab {

bool isWindowedMode(core::RenderMode mode) {
  return mode == core::RenderMode::Slicer || mode == core::RenderMode::Mip || mode == core::RenderMode::MinIp;
}

TransferFunction greyWindowTransfer(const WindowLevel& window, double lo, double hi) {
  const double bottom = window.level - 0.5 * window.width, top = window.level + 0.5 * window.width;
  TransferPreset ramp;
  ramp.id = "grey-window";
  ramp.name = "Grey window";
  ramp.range = PresetRange::Absolute;
  ramp.color = {{bottom, 0, 0, 0}, {top, 1, 1, 1}};
  ramp.opacity = {{bottom, 0}, {bottom + kOpacityRiseShare * window.width, 1}};
  return TransferFunction::fromPreset(ramp, lo, hi); // cut to the data range, evaluated at its ends
}

TransferFunction greyWindowTransfer(const VolumeInfo& info) {
  return greyWindowTransfer(projectionWindow(info), info.range[0], info.range[1]);
}

} // namespace voxlab
