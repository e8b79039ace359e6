// Defaults defined once (issue 11, item 10): the Phong coefficients and early termination live
// in core/RenderParams.h, the reference's rays per pixel and step in core/ReferenceRender.h, and
// every other layer reads them. Each check fails when a layer writes its own number again and
// it drifts from core's.
#include "SceneSetup.h"
#include "SideComparison.h"
#include "SideSettings.h"
#include "TransferFunction.h"
#include "TransferPreset.h"
#include "core/ReferenceRender.h"
#include "core/RenderParams.h"
#include "vtk/Technique.h"

#include <catch2/catch.hpp>

#include <vtkNew.h>
#include <vtkVolumeProperty.h>

using namespace voxlab;

TEST_CASE("the window's, the presets' and the mapper's default lighting are core's", "[app][defaults]") {
  const core::Lighting core;
  const ShadingSettings side; // what a side of the window (and its render-settings dock) starts with
  CHECK(static_cast<float>(side.ambient) == core.ambient);
  CHECK(static_cast<float>(side.diffuse) == core.diffuse);
  CHECK(static_cast<float>(side.specular) == core.specular);
  CHECK(static_cast<float>(side.specularPower) == core.specularPower);
  // In double exactly the named constants (sessions write 0.1, not 0.1f widened).
  CHECK(side.ambient == 0.1);
  CHECK(side.diffuse == 0.7);
  CHECK(side.specular == 0.2);
  CHECK(side.specularPower == 10.0);
  const TransferPreset preset; // a preset that states no lighting
  CHECK(preset.ambient == side.ambient);
  CHECK(preset.diffuse == side.diffuse);
  CHECK(preset.specular == side.specular);
  CHECK(preset.specularPower == side.specularPower);
  // The VTK property a default side builds carries the same numbers to every mapper.
  vtkNew<vtkVolumeProperty> property;
  buildProperty(TransferFunction(0.0, 1.0), SideSettings{}, property);
  CHECK(property->GetAmbient() == side.ambient);
  CHECK(property->GetDiffuse() == side.diffuse);
  CHECK(property->GetSpecular() == side.specular);
  CHECK(property->GetSpecularPower() == side.specularPower);
}

TEST_CASE("early termination and the reference settings have one default", "[app][defaults]") {
  CHECK(Technique{}.earlyTerminationAlpha == core::RenderParams{}.earlyTerminationAlpha);
  CHECK(core::RenderParams{}.earlyTerminationAlpha == 0.99f);
  const core::ReferenceOptions core;
  CHECK(core.supersample == 3);
  CHECK(core.stepScale == 0.125);
  CHECK(Technique{}.referenceSupersample == core.supersample);
  CHECK(Technique{}.referenceStepScale == core.stepScale);
  CHECK(ReferenceRequest{}.supersample == core.supersample);
  CHECK(ReferenceRequest{}.stepScale == core.stepScale);
}
