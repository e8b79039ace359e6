#include "RayProbe.h"

#include "vtk/RayCastMapper.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace voxlab {

ProbeResult probeSide(ComparisonScene& scene, Side side, int x, int y) {
  ProbeResult result;
  if (side == Side::Right && scene.layout() == ViewLayout::Single) {
    result.why = "the right side is hidden (single view)";
    return result;
  }
  auto* ours = RayCastMapper::SafeDownCast(scene.mapper(side));
  if (!ours) {
    result.why = "not available for VTK's mapper '" + scene.mapperId(side) + "' (it does not expose its samples)";
    return result;
  }
  vtkRenderer* ren = scene.renderer(side);
  const int* origin = ren->GetOrigin();
  const int* size = ren->GetSize();
  if (x < 0 || y < 0 || x >= size[0] || y >= size[1]) {
    result.why = "the pixel lies outside the side's view";
    return result;
  }
  const auto samples = ours->ProbeDisplayPixel(origin[0] + x, origin[1] + y);
  result.available = true;
  result.samples.reserve(samples.size());
  for (const auto& s : samples) {
    result.samples.push_back({s.t, s.value, s.opacity, s.r, s.g, s.b, s.a});
  }
  return result;
}

bool sideAtDisplayPixel(ComparisonScene& scene, int x, int y, Side& side, int& localX, int& localY) {
  for (Side s : {Side::Left, Side::Right}) {
    if (s == Side::Right && scene.layout() == ViewLayout::Single) continue;
    vtkRenderer* ren = scene.renderer(s);
    const int* origin = ren->GetOrigin();
    const int* size = ren->GetSize();
    if (x >= origin[0] && y >= origin[1] && x < origin[0] + size[0] && y < origin[1] + size[1]) {
      side = s;
      localX = x - origin[0];
      localY = y - origin[1];
      return true;
    }
  }
  return false;
}

} // namespace voxlab
