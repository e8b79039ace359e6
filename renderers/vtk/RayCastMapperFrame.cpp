// RayCastMapper's frame: where the image lands, the frame's key, computing it here or on a
// FrameJob, and showing it.
#include "vtk/RayCastMapper.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPropCollection.h>
#include <vtkRayCastImageDisplayHelper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace voxlab {
namespace {
constexpr int kTile = 32;                // pixels per tile edge: a tile's rays stay in cache together
constexpr double kInteractiveRate = 1.0; // desired frames/s above which VTK is interacting

void toMat4(vtkMatrix4x4* m, core::Mat4& out) {
  for (int i = 0; i < 16; ++i) out.m[i] = m->GetElement(i / 4, i % 4);
}

// FNV-1a over the bytes of what a frame depends on.
struct KeyHash {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <class T> void add(const T& v) { bytes(&v, sizeof v); }
};

// The world <- index matrix of the volume: its placement times spacing and origin.
void worldFromIndexOf(vtkVolume* vol, vtkImageData* input, vtkMatrix4x4* out) {
  double spacing[3], origin[3];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  vtkNew<vtkMatrix4x4> dataFromIndex;
  for (int i = 0; i < 3; ++i) {
    dataFromIndex->SetElement(i, i, spacing[i]);
    dataFromIndex->SetElement(i, 3, origin[i]);
  }
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), dataFromIndex, out);
}

// VTK's cropping and clipping planes as the ray caster's index-space region. Cropping planes
// are in the data's coordinates (origin and spacing, before the volume's matrix) and only the
// subvolume flags are supported, as by the GPU mapper's common use; clipping planes are world
// planes keeping the side their normal points to. Non-finite planes are dropped.
core::ClipRegion clipRegionOf(vtkVolumeMapper* mapper, vtkImageData* input, vtkMatrix4x4* worldFromIndex) {
  core::ClipRegion region;
  if (mapper->GetCropping() && mapper->GetCroppingRegionFlags() == VTK_CROP_SUBVOLUME) {
    double planes[6], spacing[3], origin[3];
    mapper->GetCroppingRegionPlanes(planes);
    input->GetSpacing(spacing);
    input->GetOrigin(origin);
    for (int a = 0; a < 3; ++a) {
      double lo = (planes[2 * a] - origin[a]) / spacing[a], hi = (planes[2 * a + 1] - origin[a]) / spacing[a];
      if (lo > hi) std::swap(lo, hi); // a negative spacing
      if (std::isfinite(lo) && std::isfinite(hi)) region.lo[a] = lo, region.hi[a] = hi;
    }
  }
  if (vtkPlaneCollection* planes = mapper->GetClippingPlanes()) {
    vtkCollectionSimpleIterator it;
    planes->InitTraversal(it);
    for (vtkPlane* p = planes->GetNextPlane(it); p && region.planeCount < core::ClipRegion::kMaxPlanes;
         p = planes->GetNextPlane(it)) {
      double n[3], o[3];
      p->GetNormal(n);
      p->GetOrigin(o);
      // Keep n.(x - o) >= 0 with x = A i + b: (A^T n).i + n.(b - o) >= 0.
      double* q = region.planes[region.planeCount];
      bool finite = true;
      for (int c = 0; c < 3; ++c) {
        q[c] = n[0] * worldFromIndex->GetElement(0, c) + n[1] * worldFromIndex->GetElement(1, c) +
               n[2] * worldFromIndex->GetElement(2, c);
        finite = finite && std::isfinite(q[c]);
      }
      q[3] = 0.0;
      for (int r = 0; r < 3; ++r) q[3] += n[r] * (worldFromIndex->GetElement(r, 3) - o[r]);
      if (finite && std::isfinite(q[3]) && (q[0] != 0.0 || q[1] != 0.0 || q[2] != 0.0)) ++region.planeCount;
    }
  }
  return region;
}
} // namespace

bool RayCastMapper::SetupFrame(vtkRenderer* ren, vtkVolume* vol, int factor, FrameSetup& f) const {
  vtkImageData* input = vtkImageData::SafeDownCast(const_cast<RayCastMapper*>(this)->GetInput());
  int* size = ren->GetSize();
  const int W = std::max(1, size[0]), H = std::max(1, size[1]);
  vtkCamera* cam = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> ndcFromWorld;
  ndcFromWorld->DeepCopy(cam->GetCompositeProjectionTransformMatrix(static_cast<double>(W) / H, -1, 1));
  vtkNew<vtkMatrix4x4> worldFromNdc;
  vtkMatrix4x4::Invert(ndcFromWorld, worldFromNdc);
  vtkNew<vtkMatrix4x4> worldFromIndex;
  worldFromIndexOf(vol, input, worldFromIndex);
  vtkNew<vtkMatrix4x4> indexFromWorld;
  vtkMatrix4x4::Invert(worldFromIndex, indexFromWorld);

  core::FrameGeometry& g = f.g;
  g = {};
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
  g.clip = clipRegionOf(const_cast<RayCastMapper*>(this), input, worldFromIndex);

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
  if (x1 <= x0 || y1 <= y0) return false; // off screen
  g.originX = x0;
  g.originY = y0;
  f.x0 = x0;
  f.y0 = y0;
  f.iw = x1 - x0;
  f.ih = y1 - y0;
  f.vw = vw;
  f.vh = vh;
  f.factor = factor;
  f.depth = allInFront ? static_cast<float>(std::clamp(nearestDepth, 0.0, 1.0)) : -1.0f;
  return true;
}

std::uint64_t RayCastMapper::FrameKey(vtkRenderer* ren, vtkVolume* vol) {
  // Everything a full frame depends on: the camera at the renderer's size, the volume's
  // placement, and the modification times of the mapper (its technique), the volume (its
  // property and transfer functions), the data, the back property and the light.
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input || !ren || !vol) return 0;
  KeyHash k;
  int* size = ren->GetSize();
  const int W = std::max(1, size[0]), H = std::max(1, size[1]);
  k.add(W);
  k.add(H);
  vtkMatrix4x4* ndc = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(static_cast<double>(W) / H, -1, 1);
  k.bytes(ndc->GetData(), 16 * sizeof(double));
  vtkNew<vtkMatrix4x4> worldFromIndex;
  worldFromIndexOf(vol, input, worldFromIndex);
  k.bytes(worldFromIndex->GetData(), 16 * sizeof(double));
  const core::ClipRegion clip = clipRegionOf(this, input, worldFromIndex); // planes change on their own
  k.bytes(clip.lo, sizeof clip.lo); // member by member: the struct has padding
  k.bytes(clip.hi, sizeof clip.hi);
  k.add(clip.planeCount);
  k.bytes(clip.planes, sizeof clip.planes);
  k.add(this->GetMTime());
  k.add(vol->GetMTime());
  k.add(input->GetMTime());
  if (vtkDataArray* s = input->GetPointData()->GetScalars()) k.add(s->GetMTime());
  if (this->TechniqueSettings.backProperty) k.add(this->TechniqueSettings.backProperty->GetMTime());
  this->ReadLights(ren);
  k.bytes(this->LightScale, sizeof this->LightScale);
  // Other props end the rays where they are opaque (depth limits): which are shown, and their state.
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  for (vtkProp* p = props->GetNextProp(it); p; p = props->GetNextProp(it)) {
    if (p == vol || !p->GetVisibility()) continue;
    k.add(p->GetMTime());
  }
  return k.h == 0 ? 1 : k.h;
}

void RayCastMapper::SetAsyncFullFrames(bool on, std::function<void()> frameReady) {
  this->Job.cancel();
  this->AsyncFullFrames = on;
  this->FrameReady = std::move(frameReady);
}

void RayCastMapper::Render(vtkRenderer* ren, vtkVolume* vol) {
  const double start = vtkTimerLog::GetUniversalTime();
  if (this->GetInputAlgorithm()) this->GetInputAlgorithm()->Update();
  if (!this->CheckInput()) return;
  vtkRenderWindow* win = ren->GetRenderWindow();
  const Technique& t = this->TechniqueSettings;
  const bool interactive = t.interactiveAdjust && win && win->GetDesiredUpdateRate() >= kInteractiveRate;
  this->LastRendererOrigin[0] = ren->GetOrigin()[0];
  this->LastRendererOrigin[1] = ren->GetOrigin()[1];
  if (!this->AsyncFullFrames || t.reference || !t.interactiveAdjust) {
    // Every frame here, as `voxlab render` and the benches time it.
    this->Job.cancel();
    this->RenderNow(ren, vol, interactive, 0);
    this->ShowFrame(ren, vol);
    this->LastRenderMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
    this->TimeToDraw = this->LastRenderMs / 1000.0;
    return;
  }
  const std::uint64_t key = this->FrameKey(ren, vol);
  // A job for another key: a full one is stale and never shown; a coarse one goes on while the
  // camera moves (its frame is the newest the view can show) and is stale once it rests.
  if (this->Job.key() != key && (this->Job.full() || !interactive)) this->Job.cancel();
  FrameImage done;
  if (this->Job.take(done)) {
    if (done.converge > 0) {
      this->AddConverged(std::move(done));
    } else {
      this->Adopt(std::move(done));
    }
  }
  const bool released = this->LastRenderInMotion && !interactive; // the camera came to rest
  this->LastRenderInMotion = interactive;
  if (interactive) {
    if (this->Shown.key != key && !this->Job.running()) this->StartFrameJob(ren, vol, key, true);
  } else {
    const bool coarseComing = this->Job.running() && this->Job.key() == key && !this->Job.full();
    if (this->Shown.key != key && !coarseComing) {
      // The placeholder of a new key: after a motion its last coarse frame comes from the
      // worker as the others did; a jump at rest (keys, parameters) shows it at once.
      if (released && !this->Shown.full) {
        this->StartFrameJob(ren, vol, key, true);
      } else {
        this->RenderNow(ren, vol, true, key);
      }
    }
    if (this->Shown.key == key && !this->Shown.full && !this->Job.running()) this->StartFrameJob(ren, vol, key, false);
    if (this->WantsConvergeFrame(key)) this->StartFrameJob(ren, vol, key, false, this->Average.frames());
  }
  this->ShowFrame(ren, vol);
  this->TimeToDraw = (vtkTimerLog::GetUniversalTime() - start);
}

void RayCastMapper::RenderNow(vtkRenderer* ren, vtkVolume* vol, bool interactive, std::uint64_t key) {
  const double start = vtkTimerLog::GetUniversalTime();
  const int factor = interactive ? std::max(1, this->TechniqueSettings.interactiveImageFactor) : 1;
  FrameSetup f;
  FrameImage frame;
  frame.key = key;
  frame.full = !interactive;
  if (!this->BindInput() || !this->SetupFrame(ren, vol, factor, f)) {
    this->Shown = std::move(frame); // nothing to show for this key
    this->AverageKey = 0;
    return;
  }
  this->ReadLights(ren);
  this->HaveFrame = true;
  this->PreparedFactor = factor;
  this->Caster->prepare(this->BuildParams(vol, interactive), f.g);
  this->ShownDepthLimits = this->DepthLimits(ren, f);
  this->Caster->setDepthLimits(this->ShownDepthLimits.empty() ? nullptr : this->ShownDepthLimits.data(), f.iw);
  frame.rgba.assign(static_cast<std::size_t>(f.iw) * f.ih * 4, 0);
  const int iw = f.iw, ih = f.ih;
  const int tilesX = (iw + kTile - 1) / kTile, tilesY = (ih + kTile - 1) / kTile;
  const core::RayCaster& caster = *this->Caster;
  unsigned char* image = frame.rgba.data();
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
  const Technique& t = this->TechniqueSettings;
  if (t.reference) {
    core::ReferenceOptions o;
    o.supersample = t.referenceSupersample;
    o.stepScale = t.referenceStepScale;
    o.field = t.referenceField;
    o.progress = t.referenceProgress;
    o.threads = t.threads;
    this->LastReferenceComplete = caster.renderReferenceTile(o, 0, 0, iw, ih, image, iw);
  } else if (t.threads > 0) {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{t.threads}, castTiles);
  } else {
    castTiles();
  }
  for (const core::RenderStats& s : stats) frame.stats += s;
  frame.size[0] = iw;
  frame.size[1] = ih;
  frame.viewport[0] = f.vw;
  frame.viewport[1] = f.vh;
  frame.origin[0] = f.x0;
  frame.origin[1] = f.y0;
  frame.depth = f.depth;
  frame.factor = factor;
  frame.plan = caster.plan().describe();
  frame.derivedBytes = caster.derivedBytes();
  frame.renderMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
  this->Adopt(std::move(frame));
}

void RayCastMapper::StartFrameJob(vtkRenderer* ren, vtkVolume* vol, std::uint64_t key, bool interactive, int converge) {
  const int factor = interactive ? std::max(1, this->TechniqueSettings.interactiveImageFactor) : 1;
  FrameSetup f;
  if (!this->BindInput() || !this->SetupFrame(ren, vol, factor, f)) {
    this->Shown = {};
    this->AverageKey = 0;
    this->Shown.key = key; // off screen: nothing to show for this key
    this->Shown.full = true;
    return;
  }
  FrameJob::Input in;
  this->ReadLights(ren);
  in.params = this->BuildParams(vol, interactive);
  in.geometry = f.g;
  in.depthLimits = this->DepthLimits(ren, f); // the Z-buffer is read here, on the GL thread
  in.frame.key = key;
  in.frame.size[0] = f.iw;
  in.frame.size[1] = f.ih;
  in.frame.viewport[0] = f.vw;
  in.frame.viewport[1] = f.vh;
  in.frame.origin[0] = f.x0;
  in.frame.origin[1] = f.y0;
  in.frame.depth = f.depth;
  in.frame.factor = factor;
  in.frame.full = !interactive;
  in.frame.converge = converge;
  if (converge > 0) {
    const core::ConvergeOffsets o = core::convergeOffsets(converge);
    in.geometry.pixelX = o.pixelX;
    in.geometry.pixelY = o.pixelY;
    in.params.sampleShift = o.sampleShift;
  }
  in.threads = this->TechniqueSettings.threads;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  in.keepAlive = input->GetPointData()->GetScalars();
  this->PreparedFactor = factor; // the worker prepares the caster before anything else
  this->Caster->setDepthLimits(nullptr, 0);
  this->Job.start(*this->Caster, std::move(in), this->FrameReady);
}

void RayCastMapper::SetConverge(bool on, int maxFrames, double threshold) {
  this->ConvergeOn = on;
  this->ConvergeMax = std::max(1, maxFrames);
  this->ConvergeThreshold = std::max(0.0, threshold);
}

bool RayCastMapper::WantsConvergeFrame(std::uint64_t key) const {
  return this->ConvergeOn && this->AsyncFullFrames && key != 0 && this->Shown.key == key && this->Shown.full &&
         this->AverageKey == key && !this->Shown.rgba.empty() && !this->Job.running() && !this->Job.hasResult() &&
         this->Average.frames() < this->ConvergeMax && !(this->Average.lastChange() < this->ConvergeThreshold);
}

bool RayCastMapper::IsConverging() const {
  if (!this->ConvergeOn || this->AverageKey == 0 || this->AverageKey != this->Shown.key) return false;
  return this->Average.frames() < this->ConvergeMax && !(this->Average.lastChange() < this->ConvergeThreshold);
}

void RayCastMapper::AddConverged(FrameImage&& frame) {
  FrameImage& s = this->Shown;
  // Only onto the full frame of the same key and rectangle; anything else is stale.
  if (frame.key != s.key || !s.full || this->AverageKey != s.key || frame.size[0] != s.size[0] ||
      frame.size[1] != s.size[1] || frame.origin[0] != s.origin[0] || frame.origin[1] != s.origin[1])
    return;
  if (!this->Average.add(frame.rgba.data(), frame.size[0], frame.size[1])) return;
  this->Average.average(s.rgba.data());
  this->ConvergeMs += frame.renderMs;
}

void RayCastMapper::Adopt(FrameImage&& frame) {
  this->Shown = std::move(frame);
  this->AverageKey = 0;
  if (this->Shown.full && this->Shown.key != 0 && !this->Shown.rgba.empty()) { // frame 0 of the average
    this->Average.reset(this->Shown.size[0], this->Shown.size[1]);
    this->Average.add(this->Shown.rgba.data(), this->Shown.size[0], this->Shown.size[1]);
    this->AverageKey = this->Shown.key;
    this->ConvergeMs = this->Shown.renderMs;
  }
  this->LastStats = this->Shown.stats;
  this->PlanDescription = this->Shown.plan;
  this->DerivedBytes = this->Shown.derivedBytes;
  this->LastInteractive = !this->Shown.full;
  this->LastRenderMs = this->Shown.renderMs;
}

void RayCastMapper::ShowFrame(vtkRenderer* ren, vtkVolume* vol) {
  FrameImage& s = this->Shown;
  if (s.rgba.empty()) return;
  int inUse[2] = {s.size[0], s.size[1]};
  this->Display->RenderTexture(vol, ren, s.size, s.viewport, inUse, s.origin, s.depth, s.rgba.data());
}

std::vector<float> RayCastMapper::DepthLimits(vtkRenderer* ren, const FrameSetup& f) const {
  // Opaque geometry drawn before the volume (axes, widgets, surfaces) ends the rays where it
  // is, as VTK's own CPU mapper does; background pixels (depth 1) leave them alone.
  std::vector<float> limits;
  vtkRenderWindow* win = ren->GetRenderWindow();
  if (!win || ren->GetNumberOfPropsRendered() == 0) return limits;
  const int x0 = f.x0, y0 = f.y0, iw = f.iw, ih = f.ih, factor = f.factor;
  const core::FrameGeometry& g = f.g;
  int* origin = ren->GetOrigin();
  int* size = ren->GetSize();
  const int wx0 = origin[0] + x0 * factor, wy0 = origin[1] + y0 * factor;
  const int wx1 = std::min(origin[0] + size[0], origin[0] + (x0 + iw) * factor) - 1;
  const int wy1 = std::min(origin[1] + size[1], origin[1] + (y0 + ih) * factor) - 1;
  if (wx1 < wx0 || wy1 < wy0) return limits;
  std::vector<float> z(static_cast<std::size_t>(wx1 - wx0 + 1) * (wy1 - wy0 + 1));
  if (!win->GetZbufferData(wx0, wy0, wx1, wy1, z.data())) return limits;
  const int zw = wx1 - wx0 + 1;
  bool any = false;
  limits.assign(static_cast<std::size_t>(iw) * ih, INFINITY);
  for (int j = 0; j < ih; ++j) {
    for (int i = 0; i < iw; ++i) {
      const int zx = std::min(zw - 1, i * factor + factor / 2), zy = std::min(wy1 - wy0, j * factor + factor / 2);
      const float depth = z[static_cast<std::size_t>(zy) * zw + zx];
      if (!(depth < 1.0f)) continue;
      const double nx = 2.0 * (x0 + i + 0.5) / g.viewportWidth - 1.0;
      const double ny = 2.0 * (y0 + j + 0.5) / g.viewportHeight - 1.0;
      const core::Vec3 nearW = g.worldFromNdc.transformPoint({nx, ny, -1.0});
      const core::Vec3 hitW = g.worldFromNdc.transformPoint({nx, ny, 2.0 * depth - 1.0});
      limits[static_cast<std::size_t>(j) * iw + i] = static_cast<float>(core::length(hitW - nearW));
      any = true;
    }
  }
  if (!any) limits.clear();
  return limits;
}

} // namespace voxlab
