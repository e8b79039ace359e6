#include "ViewChoice.h"

#include "VolumeInfo.h"

#include <algorithm>

namespace voxlab {

ViewOrientation initialOrientation(const VolumeInfo& info) {
  double extent[3];
  for (int a = 0; a < 3; ++a) extent[a] = std::max(1, info.dims[a]) * std::max(0.0, info.spacing[a]);
  const int thin = static_cast<int>(std::min_element(extent, extent + 3) - extent);
  const double largest = *std::max_element(extent, extent + 3);
  if (largest > 0.0 && extent[thin] * 8.0 < largest) {
    static constexpr ViewOrientation along[3] = {ViewOrientation::Right, ViewOrientation::Anterior,
                                                 ViewOrientation::Superior};
    return along[thin];
  }
  const bool medical = info.modality == "CT" || info.modality == "MR";
  return medical ? ViewOrientation::Anterior : ViewOrientation::Default;
}

} // namespace voxlab
