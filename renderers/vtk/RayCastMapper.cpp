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
constexpr int kTableSize = 4096;     // transfer-function entries over the data range
constexpr int kTile = 32;            // pixels per tile edge: a tile's rays stay in cache together
constexpr double kInteractiveRate = 1.0; // desired frames/s above which VTK is interacting

void toMat4(vtkMatrix4x4* m, core::Mat4& out) {
  for (int i = 0; i < 16; ++i) out.m[i] = m->GetElement(i / 4, i % 4);
}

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
  if (this->Display) this->Display->Delete();
}

void RayCastMapper::SetTechnique(const Technique& technique) {
  this->TechniqueSettings = technique;
  this->Modified();
}

void RayCastMapper::ReleaseGraphicsResources(vtkWindow* window) {
  if (this->Display) this->Display->ReleaseGraphicsResources(window);
}

bool RayCastMapper::BindInput() {
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input) return false;
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 1) {
    vtkErrorMacro("VoxLab's ray caster renders single-component point scalars only");
    return false;
  }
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

void RayCastMapper::Render(vtkRenderer* ren, vtkVolume* vol) {
  const double start = vtkTimerLog::GetUniversalTime();
  if (this->GetInputAlgorithm()) this->GetInputAlgorithm()->Update();
  if (!this->BindInput()) return;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  vtkRenderWindow* win = ren->GetRenderWindow();
  const bool interactive = this->TechniqueSettings.interactiveAdjust && win &&
                           win->GetDesiredUpdateRate() >= kInteractiveRate;
  const int factor = interactive ? std::max(1, this->TechniqueSettings.interactiveImageFactor) : 1;

  // Camera and placement -> frame geometry.
  int* size = ren->GetSize();
  const int W = std::max(1, size[0]), H = std::max(1, size[1]);
  vtkCamera* cam = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> ndcFromWorld;
  ndcFromWorld->DeepCopy(cam->GetCompositeProjectionTransformMatrix(static_cast<double>(W) / H, -1, 1));
  vtkNew<vtkMatrix4x4> worldFromNdc;
  vtkMatrix4x4::Invert(ndcFromWorld, worldFromNdc);
  double spacing[3], origin[3];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  vtkNew<vtkMatrix4x4> worldFromIndex;
  vtkNew<vtkMatrix4x4> dataFromIndex;
  for (int i = 0; i < 3; ++i) {
    dataFromIndex->SetElement(i, i, spacing[i]);
    dataFromIndex->SetElement(i, 3, origin[i]);
  }
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), dataFromIndex, worldFromIndex);
  vtkNew<vtkMatrix4x4> indexFromWorld;
  vtkMatrix4x4::Invert(worldFromIndex, indexFromWorld);

  core::FrameGeometry g;
  toMat4(worldFromNdc, g.worldFromNdc);
  toMat4(indexFromWorld, g.indexFromWorld);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g.normalFromIndex.m[r * 3 + c] = indexFromWorld->GetElement(c, r);
  int dims[3];
  input->GetDimensions(dims);
  const double centreIndex[4] = {(dims[0] - 1) * 0.5, (dims[1] - 1) * 0.5, (dims[2] - 1) * 0.5, 1.0};
  double centre[4];
  worldFromIndex->MultiplyPoint(centreIndex, centre);
  g.worldCenter = {centre[0], centre[1], centre[2]};
  const int vw = (W + factor - 1) / factor, vh = (H + factor - 1) / factor;
  g.viewportWidth = vw;
  g.viewportHeight = vh;

  // Only the pixels the volume's box covers are cast; the nearest corner gives the depth.
  int x0 = 0, y0 = 0, x1 = vw, y1 = vh;
  double nearestDepth = 1.0;
  bool allInFront = true;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (int c = 0; c < 8; ++c) {
    const double ci[4] = {(c & 1) ? dims[0] - 1.0 : 0.0, (c & 2) ? dims[1] - 1.0 : 0.0,
                          (c & 4) ? dims[2] - 1.0 : 0.0, 1.0};
    double w[4], n[4];
    worldFromIndex->MultiplyPoint(ci, w);
    ndcFromWorld->MultiplyPoint(w, n);
    if (n[3] <= 0.0) { allInFront = false; break; }
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], n[a] / n[3]);
      hi[a] = std::max(hi[a], n[a] / n[3]);
    }
    nearestDepth = std::min(nearestDepth, 0.5 * (n[2] / n[3] + 1.0));
  }
  if (allInFront) {
    x0 = std::clamp(static_cast<int>(std::floor((lo[0] + 1) * 0.5 * vw)) - 1, 0, vw);
    x1 = std::clamp(static_cast<int>(std::ceil((hi[0] + 1) * 0.5 * vw)) + 1, 0, vw);
    y0 = std::clamp(static_cast<int>(std::floor((lo[1] + 1) * 0.5 * vh)) - 1, 0, vh);
    y1 = std::clamp(static_cast<int>(std::ceil((hi[1] + 1) * 0.5 * vh)) + 1, 0, vh);
  }
  if (x1 <= x0 || y1 <= y0) return; // off screen
  g.originX = x0;
  g.originY = y0;
  const int iw = x1 - x0, ih = y1 - y0;

  this->ReadLights(ren);
  this->LastRendererOrigin[0] = ren->GetOrigin()[0];
  this->LastRendererOrigin[1] = ren->GetOrigin()[1];
  this->LastFactor = factor;
  this->HaveFrame = true;
  this->Caster->prepare(this->BuildParams(vol, interactive), g);
  this->ComputeDepthLimits(ren, g, x0, y0, iw, ih, factor);
  this->PlanDescription = this->Caster->plan().describe();
  this->Image.assign(static_cast<std::size_t>(iw) * ih * 4, 0);
  const int tilesX = (iw + kTile - 1) / kTile, tilesY = (ih + kTile - 1) / kTile;
  const core::RayCaster& caster = *this->Caster;
  unsigned char* image = this->Image.data();
  vtkSMPThreadLocal<core::RenderStats> stats;
  auto castTiles = [&] {
    vtkSMPTools::For(0, static_cast<vtkIdType>(tilesX) * tilesY, [&](vtkIdType b, vtkIdType e) {
      core::RenderStats& local = stats.Local();
      for (vtkIdType t = b; t < e; ++t) {
        const int tx = static_cast<int>(t % tilesX) * kTile, ty = static_cast<int>(t / tilesX) * kTile;
        caster.renderTile(tx, ty, std::min(iw, tx + kTile), std::min(ih, ty + kTile), image, iw, &local);
      }
    });
  };
  if (this->TechniqueSettings.reference) {
    core::ReferenceOptions o;
    o.supersample = this->TechniqueSettings.referenceSupersample;
    o.stepScale = this->TechniqueSettings.referenceStepScale;
    o.field = this->TechniqueSettings.referenceField;
    o.progress = this->TechniqueSettings.referenceProgress;
    o.threads = this->TechniqueSettings.threads;
    this->LastReferenceComplete = caster.renderReferenceTile(o, 0, 0, iw, ih, image, iw);
  } else if (this->TechniqueSettings.threads > 0) {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{this->TechniqueSettings.threads}, castTiles);
  } else {
    castTiles();
  }

  this->LastStats = {};
  for (const core::RenderStats& s : stats) this->LastStats += s;
  int memory[2] = {iw, ih}, viewport[2] = {vw, vh}, inUse[2] = {iw, ih}, imageOrigin[2] = {x0, y0};
  const float depth = allInFront ? static_cast<float>(std::clamp(nearestDepth, 0.0, 1.0)) : -1.0f;
  this->Display->RenderTexture(vol, ren, memory, viewport, inUse, imageOrigin, depth, image);
  this->LastInteractive = interactive;
  this->LastRenderMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
  this->TimeToDraw = this->LastRenderMs / 1000.0;
}

std::vector<core::RayCaster::ProbeSample> RayCastMapper::ProbeDisplayPixel(int x, int y) const {
  if (!this->HaveFrame || !this->Caster || !this->Caster->hasVolume()) return {};
  const int f = std::max(1, this->LastFactor);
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

void RayCastMapper::ComputeDepthLimits(vtkRenderer* ren, const core::FrameGeometry& g, int x0, int y0,
                                       int iw, int ih, int factor) {
  // Opaque geometry drawn before the volume (axes, widgets, surfaces) ends the rays where it
  // is, as VTK's own CPU mapper does; background pixels (depth 1) leave them alone.
  this->DepthLimits.clear();
  this->Caster->setDepthLimits(nullptr, 0);
  vtkRenderWindow* win = ren->GetRenderWindow();
  if (!win || ren->GetNumberOfPropsRendered() == 0) return;
  int* origin = ren->GetOrigin();
  int* size = ren->GetSize();
  const int wx0 = origin[0] + x0 * factor, wy0 = origin[1] + y0 * factor;
  const int wx1 = std::min(origin[0] + size[0], origin[0] + (x0 + iw) * factor) - 1;
  const int wy1 = std::min(origin[1] + size[1], origin[1] + (y0 + ih) * factor) - 1;
  if (wx1 < wx0 || wy1 < wy0) return;
  std::vector<float> z(static_cast<std::size_t>(wx1 - wx0 + 1) * (wy1 - wy0 + 1));
  if (!win->GetZbufferData(wx0, wy0, wx1, wy1, z.data())) return;
  const int zw = wx1 - wx0 + 1;
  bool any = false;
  this->DepthLimits.assign(static_cast<std::size_t>(iw) * ih, INFINITY);
  for (int j = 0; j < ih; ++j) {
    for (int i = 0; i < iw; ++i) {
      const int zx = std::min(zw - 1, i * factor + factor / 2), zy = std::min(wy1 - wy0, j * factor + factor / 2);
      const float depth = z[static_cast<std::size_t>(zy) * zw + zx];
      if (!(depth < 1.0f)) continue;
      const double nx = 2.0 * (x0 + i + 0.5) / g.viewportWidth - 1.0;
      const double ny = 2.0 * (y0 + j + 0.5) / g.viewportHeight - 1.0;
      const core::Vec3 nearW = g.worldFromNdc.transformPoint({nx, ny, -1.0});
      const core::Vec3 hitW = g.worldFromNdc.transformPoint({nx, ny, 2.0 * depth - 1.0});
      this->DepthLimits[static_cast<std::size_t>(j) * iw + i] = static_cast<float>(core::length(hitW - nearW));
      any = true;
    }
  }
  if (any) {
    this->Caster->setDepthLimits(this->DepthLimits.data(), iw);
  } else {
    this->DepthLimits.clear();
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
