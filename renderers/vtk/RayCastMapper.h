#pragma once
// VoxLab's CPU ray-casting mapper, in VTK's conventions: input through the pipeline, colour,
// opacity, shading and interpolation from vtkVolumeProperty, the camera from the renderer. It
// turns VTK state into one core::RenderParams per frame, runs core::RayCaster over image tiles
// on all cores with vtkSMPTools, and shows the image with vtkRayCastImageDisplayHelper at the
// depth of the volume's nearest point, so it composes with other props.
#include <memory>
#include <string>
#include <vector>

#include <vtkVolumeMapper.h>

#include "core/RayCaster.h"
#include "vtk/Technique.h"

class vtkRayCastImageDisplayHelper;

namespace voxlab {

// Where the opacity function first reaches half its peak over [lo, hi]: the iso value our
// mapper uses when none is set (bone on the CT presets, mid-range on the grey ramp). Public so
// comparisons can give VTK's isosurface the same value.
float autoIsoValue(vtkVolumeProperty* p, double lo, double hi);

class RayCastMapper : public vtkVolumeMapper {
public:
  static RayCastMapper* New();
  vtkTypeMacro(RayCastMapper, vtkVolumeMapper)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetTechnique(const Technique& technique);
  const Technique& GetTechnique() const { return TechniqueSettings; }

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  // The plan of the last frame ("MIP, no shading, so no gradients").
  std::string GetPlanDescription() const { return PlanDescription; }
  double GetLastRenderMs() const { return LastRenderMs; }
  // What the last frame did (samples stepped, skipped, interpolated, contributing; rays ended
  // early), summed over the threads, and the bytes our caster derived from the volume.
  const core::RenderStats& GetLastStats() const { return LastStats; }
  std::size_t GetDerivedBytes() const { return Caster ? Caster->derivedBytes() : 0; }
  bool GetLastFrameInteractive() const { return LastInteractive; }
  // The ray probe for display pixel (x, y) of the last frame's renderer (VTK's convention:
  // origin bottom-left of the window): see core::RayCaster::probe. Empty before a frame, or
  // off the volume.
  std::vector<core::RayCaster::ProbeSample> ProbeDisplayPixel(int x, int y) const;
  // False when the last reference render (Technique::reference) was cancelled.
  bool GetLastReferenceComplete() const { return LastReferenceComplete; }

  // The parameters the next frame would use, for tests and the CLI.
  core::RenderParams BuildParams(vtkVolume* vol, bool interactive) const;

protected:
  RayCastMapper();
  ~RayCastMapper() override;

private:
  RayCastMapper(const RayCastMapper&) = delete;
  void operator=(const RayCastMapper&) = delete;
  bool BindInput(); // false (with an error) for an input we cannot render
  void ComputeDepthLimits(vtkRenderer* ren, const core::FrameGeometry& g, int x0, int y0, int iw,
                          int ih, int factor);

  void ReadLights(vtkRenderer* ren); // LightScale from the renderer's first light

  Technique TechniqueSettings;
  double LightScale[3] = {1, 1, 1}; // ambient, diffuse, specular multipliers of the light
  bool LastReferenceComplete = true;
  int LastRendererOrigin[2] = {0, 0};
  int LastFactor = 1;
  bool HaveFrame = false;
  std::unique_ptr<core::RayCaster> Caster;
  vtkRayCastImageDisplayHelper* Display = nullptr;
  std::vector<unsigned char> Image;
  std::vector<float> Converted; // float copy of inputs of other scalar types
  std::vector<float> DepthLimits; // per rendered pixel: where opaque geometry ends the ray
  vtkMTimeType ConvertedTime = 0;
  std::string PlanDescription;
  double LastRenderMs = 0.0;
  core::RenderStats LastStats;
  bool LastInteractive = false;
};

} // namespace voxlab
