#include "vtk/RayCastMapper.h"

#include "core/RayCaster.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRayCastImageDisplayHelper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>

namespace voxlab {

vtkStandardNewMacro(RayCastMapper);

namespace {
constexpr int kTableSize = 4096; // transfer-function entries over the data range

core::TransferTable tableFrom(vtkVolumeProperty* p, double lo, double hi) {
  std::vector<float> rgb(3 * kTableSize), alpha(kTableSize);
  if (hi <= lo) hi = lo + 1.0;
  p->GetRGBTransferFunction(0)->GetTable(lo, hi, kTableSize, rgb.data());
  p->GetScalarOpacity(0)->GetTable(lo, hi, kTableSize, alpha.data());
  std::vector<core::Rgba> e(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    e[static_cast<std::size_t>(i)] = {rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2], alpha[static_cast<std::size_t>(i)]};
  }
  return core::TransferTable(lo, hi, std::move(e));
}

} // namespace

float autoIsoValue(vtkVolumeProperty* p, double lo, double hi) {
  std::vector<float> alpha(kTableSize);
  p->GetScalarOpacity(0)->GetTable(lo, hi, kTableSize, alpha.data());
  const float peak = *std::max_element(alpha.begin(), alpha.end());
  for (int i = 0; i < kTableSize; ++i) {
    if (peak > 0 && alpha[static_cast<std::size_t>(i)] >= 0.5f * peak) {
      return static_cast<float>(lo + (hi - lo) * i / (kTableSize - 1));
    }
  }
  return static_cast<float>(0.5 * (lo + hi));
}

namespace {

Rgb colorAt(vtkVolumeProperty* p, double value) {
  double rgb[3];
  p->GetRGBTransferFunction(0)->GetColor(value, rgb);
  return {static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2])};
}

core::ScalarKind kindOf(int vtkType, bool& supported) {
  supported = true;
  switch (vtkType) {
  case VTK_UNSIGNED_CHAR: return core::ScalarKind::UInt8;
  case VTK_SHORT: return core::ScalarKind::Int16;
  case VTK_UNSIGNED_SHORT: return core::ScalarKind::UInt16;
  case VTK_FLOAT: return core::ScalarKind::Float32;
  default: supported = false; return core::ScalarKind::Float32;
  }
}
} // namespace

RayCastMapper::RayCastMapper() : Caster(std::make_unique<core::RayCaster>()) {
  this->Display = vtkRayCastImageDisplayHelper::New();
  this->Display->SetPreMultipliedColors(1);
}

RayCastMapper::~RayCastMapper() {
  this->Job.cancel();
  if (this->Display) this->Display->Delete();
}

void RayCastMapper::SetTechnique(const Technique& technique) {
  this->TechniqueSettings = technique;
  this->Modified();
}

void RayCastMapper::ReleaseGraphicsResources(vtkWindow* window) {
  this->Job.cancel();
  this->Shown = {};
  this->AverageKey = 0;
  if (this->Display) this->Display->ReleaseGraphicsResources(window);
}

bool RayCastMapper::CheckInput() {
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input) return false;
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 1) {
    vtkErrorMacro("VoxLab's ray caster renders single-component point scalars only");
    return false;
  }
  return true;
}

bool RayCastMapper::BindInput() {
  if (!this->CheckInput()) return false;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  int dims[3];
  input->GetDimensions(dims);
  double spacing[3];
  input->GetSpacing(spacing);
  bool supported = false;
  const core::ScalarKind kind = kindOf(scalars->GetDataType(), supported);
  const vtkMTimeType version = std::max(input->GetMTime(), scalars->GetMTime());
  const void* data = scalars->GetVoidPointer(0);
  if (!supported) { // other types once to float, kept until the input changes
    if (this->ConvertedTime != version) {
      this->Converted.resize(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
      for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i) {
        this->Converted[static_cast<std::size_t>(i)] = static_cast<float>(scalars->GetTuple1(i));
      }
      this->ConvertedTime = version;
    }
    data = this->Converted.data();
  }
  this->Caster->setVolume(kind, data, dims, spacing, version);
  return true;
}

core::RenderParams RayCastMapper::BuildParams(vtkVolume* vol, bool interactive) const {
  core::RenderParams p;
  const Technique& t = this->TechniqueSettings;
  vtkImageData* input = vtkImageData::SafeDownCast(const_cast<RayCastMapper*>(this)->GetInput());
  vtkVolumeProperty* prop = vol->GetProperty();
  double range[2] = {0, 1};
  if (input && input->GetPointData()->GetScalars()) {
    input->GetPointData()->GetScalars()->GetRange(range, 0);
  }
  p.step = effectiveSampleDistance(t, input); // the step VTK's mappers get too (applyTechnique)
  if (interactive) p.step *= t.interactiveStepFactor;
  p.unitDistance = prop->GetScalarOpacityUnitDistance(0);
  p.interpolation = prop->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
                        ? core::Interpolation::Nearest
                        : core::Interpolation::Trilinear;
  if (t.interpolation) p.interpolation = *t.interpolation;
  p.gradientFilter = t.gradientFilter;
  p.opacityCorrection = t.opacityCorrection;
  p.jitter = t.jitter;
  p.preIntegration = t.preIntegration;
  p.shadeAtVoxels = t.shadeAtVoxels;
  p.adaptiveStep = t.adaptiveStep;
  p.earlyTerminationAlpha = t.earlyTerminationAlpha;
  p.skipEmptySpace = t.skipEmptySpace;
  auto lighting = [this](vtkVolumeProperty* q) {
    core::Lighting l;
    l.shade = q->GetShade(0) != 0;
    // Material coefficients times the light's colours and intensity, as VTK's shaders take
    // them (the renderer's default headlight has a black ambient colour).
    l.ambient = static_cast<float>(q->GetAmbient(0) * this->LightScale[0]);
    l.diffuse = static_cast<float>(q->GetDiffuse(0) * this->LightScale[1]);
    l.specular = static_cast<float>(q->GetSpecular(0) * this->LightScale[2]);
    l.specularPower = static_cast<float>(q->GetSpecularPower(0));
    return l;
  };
  auto side = [&](vtkVolumeProperty* q, const SideLook& look, core::RenderMode mode) {
    core::SideParams s;
    s.mode = mode;
    s.transfer = tableFrom(q, range[0], range[1]);
    s.lighting = lighting(q);
    const float iso = std::isnan(look.isoValue) ? autoIsoValue(q, range[0], range[1]) : look.isoValue;
    s.iso.value = iso;
    s.iso.refineHit = t.refineIsoHit;
    const Rgb isoRgb = look.isoColor ? *look.isoColor : colorAt(q, iso);
    s.iso.r = isoRgb[0];
    s.iso.g = isoRgb[1];
    s.iso.b = isoRgb[2];
    s.levoy.baseIntensity = std::isnan(look.levoyBase) ? iso : look.levoyBase;
    s.levoy.radius = static_cast<float>(look.levoyRadiusFraction * (range[1] - range[0]));
    const Rgb levoyRgb = look.levoyColor ? *look.levoyColor : colorAt(q, s.levoy.baseIntensity);
    s.levoy.color = {levoyRgb[0], levoyRgb[1], levoyRgb[2], look.levoyOpacity};
    return s;
  };
  p.front = side(prop, t.front, t.mode);
  p.back = side(t.backProperty ? t.backProperty.Get() : prop, t.back, t.backMode);
  p.plane.enabled = t.cutPlane;
  p.plane.point = {t.planePoint[0], t.planePoint[1], t.planePoint[2]};
  p.plane.normal = {t.planeNormal[0], t.planeNormal[1], t.planeNormal[2]};
  return p;
}

std::vector<core::RayCaster::ProbeSample> RayCastMapper::ProbeDisplayPixel(int x, int y) const {
  // The caster belongs to a running job until it is over (the probe is one user action).
  if (this->Job.running()) const_cast<FrameJob&>(this->Job).wait(1e9);
  if (!this->HaveFrame || !this->Caster || !this->Caster->hasVolume()) return {};
  const int f = std::max(1, this->PreparedFactor);
  // Display pixel -> rendered image pixel (coarsened, relative to the cast rectangle).
  const core::Ray ray = this->Caster->pixel((x - this->LastRendererOrigin[0]) / f - this->Caster->geometry().originX,
                                            (y - this->LastRendererOrigin[1]) / f - this->Caster->geometry().originY);
  return this->Caster->probe(ray);
}

void RayCastMapper::ReadLights(vtkRenderer* ren) {
  // The first switched-on light (VTK's default: a white headlight, black ambient colour);
  // none: plain coefficients. Colours count by their mean.
  this->LightScale[0] = this->LightScale[1] = this->LightScale[2] = 1.0;
  vtkLightCollection* lights = ren ? ren->GetLights() : nullptr;
  if (!lights) return;
  lights->InitTraversal();
  for (vtkLight* l = lights->GetNextItem(); l; l = lights->GetNextItem()) {
    if (!l->GetSwitch()) continue;
    auto mean = [](const double* c) { return (c[0] + c[1] + c[2]) / 3.0; };
    const double i = l->GetIntensity();
    this->LightScale[0] = i * mean(l->GetAmbientColor());
    this->LightScale[1] = i * mean(l->GetDiffuseColor());
    this->LightScale[2] = i * mean(l->GetSpecularColor());
    return;
  }
}

void RayCastMapper::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  const Technique& t = this->TechniqueSettings;
  os << indent << "Mode: " << core::modeName(t.mode) << "\n"
     << indent << "IsoValue: " << t.front.isoValue << (std::isnan(t.front.isoValue) ? " (auto)" : "") << "\n"
     << indent << "SampleDistance: " << t.sampleDistance << (t.sampleDistance > 0 ? "" : " (auto)") << "\n"
     << indent << "InteractiveAdjust: " << t.interactiveAdjust << " (image x" << t.interactiveImageFactor
     << ", step x" << t.interactiveStepFactor << ")\n"
     << indent << "Threads: " << t.threads << (t.threads > 0 ? "" : " (all)") << "\n"
     << indent << "CutPlane: " << (t.cutPlane ? "on" : "off") << "\n"
     << indent << "LastRenderMs: " << this->LastRenderMs << "\n";
}

} // namespace voxlab
