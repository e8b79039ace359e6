// The ray caster's packet path: rays of a tile in packets of one ray per SIMD lane (4 x N/4
// pixels), handed to the kernels of core/kernels, with what the kernels leave to scalar code
// done here per lane: the ray's set-up, its shorter last interval or end point (through the
// same integrators as the scalar path), the iso hit's refinement and shading, and the pixel.
#include <algorithm>
#include <cmath>

#include "core/RayCaster.h"
#include "core/RayCasterBound.h"
#include "core/kernels/Packet.h"

namespace voxlab::core {

namespace {
bool packetMode(RenderMode m) {
  return m == RenderMode::Composite || m == RenderMode::Levoy || m == RenderMode::Mip || m == RenderMode::MinIp ||
         m == RenderMode::Isosurface;
}

bool isProjection(RenderMode m) { return m == RenderMode::Mip || m == RenderMode::MinIp; }
} // namespace

bool RayCaster::preparePackets() {
  const SideParams& side = params_.front;
  if (!params_.simdKernels || plan_.cutPlane || params_.interpolation != Interpolation::Trilinear ||
      !packetMode(side.mode) || params_.gradientFilter == GradientFilter::FilterDerivative || plan_.front.preIntegrated ||
      plan_.front.adaptiveStep) {
    return false;
  }
  kernels::KernelFrame& k = st_->kernel;
  k = kernels::KernelFrame{};
  if (!bound_->layout(k.volume)) return false;
  {
    // A float volume is read through its 16-bit copy where the frame cannot tell the two apart:
    // a value step of at most an eighth of a transfer-function entry (the table's nearest entry
    // already moves a sample by up to half an entry), or 1/256 of Levoy's radius. Never for iso,
    // whose hits are found by sign changes.
    const TransferTable& t = st_->front.stepTable;
    double maxStep = 0.0;
    if (side.mode == RenderMode::Levoy) {
      maxStep = side.levoy.radius / 256.0;
    } else if (side.mode != RenderMode::Isosurface && t.size() > 1) {
      maxStep = (t.hi() - t.lo()) / static_cast<double>(t.size() - 1) / 8.0;
    }
    if (maxStep > 0.0) bound_->packedLayout(k.volume, maxStep);
  }
  const bool needsGradients = plan_.front.gradients;
  if (needsGradients && !gradientsValid_) return false;
  k.gradients.data = needsGradients ? st_->gradients.data() : nullptr;
  k.gradients.scale = st_->gradients.decodeScale();
  // Where every 4^3 block can be seen (a dense volume under a transfer function with no empty
  // range) the tables cannot skip anything: the kernels then do not read them per sample.
  const bool nothingToSkip = !isProjection(side.mode) && st_->front.everyFineVisible;
  if (st_->front.skip) {
    k.blocks.coarseX = st_->bricks.bx();
    k.blocks.coarseY = st_->bricks.by();
    k.blocks.fineX = st_->bricks.fineX();
    k.blocks.fineY = st_->bricks.fineY();
    k.blocks.macroX = st_->bricks.macroX();
    k.blocks.macroY = st_->bricks.macroY();
    if (isProjection(side.mode)) {
      const bool max = side.mode == RenderMode::Mip;
      k.blocks.coarseBound = max ? st_->bricks.maxima() : st_->bricks.minima();
      k.blocks.fineBound = max ? st_->bricks.fineMaxima() : st_->bricks.fineMinima();
      k.blocks.macroBound = max ? st_->bricks.macroMaxima() : st_->bricks.macroMinima();
      if (!st_->microBoundValid || st_->microBoundMax != max) {
        std::vector<float> lo, hi;
        bound_->microRanges(st_->microDims, lo, hi);
        st_->microBound = max ? std::move(hi) : std::move(lo);
        st_->microBound.resize(st_->microBound.size() + 1, 0.0f); // a gather may read one past
        st_->microBoundMax = max;
        st_->microBoundValid = true;
      }
      k.blocks.microBound = st_->microBound.data();
      k.blocks.microX = st_->microDims[0];
      k.blocks.microY = st_->microDims[1];
    } else if (!nothingToSkip) {
      if (!st_->front.microVisible.empty()) {
        k.blocks.microVisible = st_->front.microVisible.data();
        k.blocks.microX = st_->front.microDims[0];
        k.blocks.microY = st_->front.microDims[1];
        if (!st_->front.octantCubes.empty() && st_->front.octantCubes.size() - 3 == (st_->front.fineVisible.size() - 3) * 8) {
          k.blocks.octantCubes = st_->front.octantCubes.data();
          k.blocks.octantBlocks = static_cast<std::int32_t>((st_->front.octantCubes.size() - 3) / 8);
        }
      }
      k.blocks.coarseVisible = st_->front.visible.data();
      k.blocks.fineVisible = st_->front.fineVisible.data();
      k.blocks.macroVisible = st_->front.macroVisible.data();
    }
  }
  const TransferTable& t = st_->front.stepTable;
  k.transfer = {st_->front.planeARgb.data(), t.lookupLo(), t.lookupScale(), t.lookupLast(),
                t.lookupPre()};
  k.shade = plan_.front.shading;
  k.shadeAtVoxels = plan_.front.litAtVoxels;
  for (int i = 0; i < 9; ++i) k.shading.normalFromIndex[i] = st_->frame.normalFromIndexF[i];
  for (int a = 0; a < 3; ++a) k.shading.toLight[a] = st_->frame.toLight[a];
  if (k.shade) {
    const Lighting& l = st_->front.shader.lighting;
    k.shading.ambient = l.ambient;
    k.shading.diffuse = l.diffuse;
    k.shading.specular = l.specular;
    k.shading.highlight = st_->front.shader.table;
    k.shading.highlightSize = HeadlightShader::kTable;
    k.shading.flat2 = static_cast<float>(kFlatGradient * kFlatGradient);
  }
  if (side.mode == RenderMode::Levoy) {
    const LevoyParams& lp = side.levoy;
    k.levoy = {lp.baseIntensity, lp.radius, lp.color.a, st_->front.maxGradient, lp.color.r, lp.color.g, lp.color.b,
               st_->front.levoyStepAlpha.data(), SideContext::kLevoyLut};
    if (st_->front.skip && !st_->front.levoyFineHalf.empty()) k.levoy.fineHalf = st_->front.levoyFineHalf.data();
    k.levoy.microHalf = k.blocks.microVisible != nullptr;
  }
  k.isoValue = side.iso.value;
  k.earlyTerminationAlpha = st_->front.terminationAlpha;
  return true;
}

void RayCaster::renderTilePackets(int x0, int y0, int x1, int y1, std::uint8_t* image, int stride,
                                  RenderStats* stats) const {
  const int lanes = kernels::lanes();
  const int pw = std::min(lanes, 4), ph = std::max(1, lanes / pw);
  const RenderMode mode = params_.front.mode;
  const double dt = params_.step;
  const bool midpoint = mode == RenderMode::Composite || mode == RenderMode::Levoy;
  kernels::RayPacket packet;
  kernels::RayLanes lanesOut;
  kernels::PixelPlanes planes;
  bool vectorSetup = st_->rays.planes(planes.base, planes.dx, planes.dy);
  vectorSetup = kernels::setClipRegion(planes, geometry_.clip, bound_->dims) && vectorSetup;
  kernels::PacketPixels pixels;
  pixels.step = dt;
  pixels.midpoint = midpoint;
  pixels.count = lanes;
  Ray rays[kernels::kMaxLanes];
  // The projections' guess at a packet's extremes: the least extreme of the packets before it
  // in its row and above it in its tile (each the least extreme of its lanes), less the larger
  // of their spreads (most less least extreme) and 1/1024 of the volume's value range more.
  // Neighbouring pixels' extremes are close, so the guess is most often just under a lane's own;
  // the kernel's result does not depend on it, only its work.
  const bool projection = isProjection(mode), minimum = mode == RenderMode::MinIp;
  const float none = minimum ? INFINITY : -INFINITY;
  auto lesser = [&](float u, float w) { return u == none ? w : w == none ? u : minimum ? std::max(u, w) : std::min(u, w); };
  auto greater = [&](float u, float w) { return u == none ? w : w == none ? u : minimum ? std::min(u, w) : std::max(u, w); };
  float slack = 0.0f;
  if (projection && st_->front.skip) { // the kernel takes a guess only where it skips
    const float *lo = st_->bricks.macroMinima(), *hi = st_->bricks.macroMaxima();
    const std::size_t n = static_cast<std::size_t>(st_->bricks.macroX()) * st_->bricks.macroY() * st_->bricks.macroZ();
    float vmin = INFINITY, vmax = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) vmin = std::min(vmin, lo[i]), vmax = std::max(vmax, hi[i]);
    if (vmax >= vmin) slack = (vmax - vmin) / 1024.0f; // 0 for an empty table
  }
  struct Neighbour {
    float least, spread;
  };
  std::vector<Neighbour> above(static_cast<std::size_t>((x1 - x0 + pw - 1) / pw), Neighbour{none, 0.0f});
  for (int by = y0; by < y1; by += ph) {
    Neighbour left{none, 0.0f};
    for (int bx = x0; bx < x1; bx += pw) {
      packet = kernels::RayPacket{};
      for (int l = 0; l < lanes; ++l) {
        const int x = bx + l % pw, y = by + l / pw;
        packet.extreme[l] = none;
        const Neighbour& up = above[static_cast<std::size_t>((bx - x0) / pw)];
        const float g = lesser(left.least, up.least), margin = std::max(left.spread, up.spread) + slack;
        packet.guess[l] = g == none ? none : minimum ? g + margin : g - margin;
        const bool inside = x < x1 && y < y1;
        pixels.px[l] = inside ? x : 0;
        pixels.py[l] = inside ? y : 0;
        pixels.limit[l] = !inside ? -1.0 : depthLimits_ ? depthLimits_[static_cast<std::size_t>(y) * depthStride_ + x] : INFINITY;
        pixels.offset[l] = inside ? sampleOffsetAt(x + geometry_.originX, y + geometry_.originY, params_.jitter, params_.sampleShift) : 0.5f;
      }
      if (vectorSetup) {
        kernels::setupPacket(planes, pixels, lanesOut, packet);
        for (int l = 0; l < lanes; ++l) {
          Ray& ray = rays[l];
          ray.tNear = lanesOut.tNear[l];
          ray.tFar = lanesOut.tFar[l];
          if (!ray.hit()) continue;
          ray.origin = {lanesOut.ox[l], lanesOut.oy[l], lanesOut.oz[l]};
          ray.direction = {lanesOut.dx[l], lanesOut.dy[l], lanesOut.dz[l]};
          ray.worldOrigin = {lanesOut.wox[l], lanesOut.woy[l], lanesOut.woz[l]};
          ray.worldDirection = {lanesOut.wdx[l], lanesOut.wdy[l], lanesOut.wdz[l]};
          ray.sampleOffset = static_cast<float>(pixels.offset[l]);
        }
      } else {
        setupLanes(pixels, rays, packet);
      }
      switch (mode) {
      case RenderMode::Composite: kernels::compositePacket(st_->kernel, packet); break;
      case RenderMode::Levoy: kernels::levoyPacket(st_->kernel, packet); break;
      case RenderMode::Mip: kernels::projectionPacket(st_->kernel, packet, true); break;
      case RenderMode::MinIp: kernels::projectionPacket(st_->kernel, packet, false); break;
      default: kernels::isoPacket(st_->kernel, packet); break;
      }
      if (projection) {
        float least = none, most = none;
        for (int l = 0; l < lanes; ++l) {
          if (packet.found[l] == 0) continue;
          least = lesser(least, packet.extreme[l]);
          most = greater(most, packet.extreme[l]);
        }
        left = {least, least == none ? 0.0f : std::fabs(most - least)};
        above[static_cast<std::size_t>((bx - x0) / pw)] = left;
      }
      for (int l = 0; l < lanes; ++l) {
        const int x = bx + l % pw, y = by + l / pw;
        if (x >= x1 || y >= y1) continue;
        const Rgba c = rays[l].hit() ? finishLane(rays[l], packet, l, stats) : Rgba{};
        checkPixel(c);
        std::uint8_t* p = image + (static_cast<std::size_t>(y) * stride + x) * 4;
        p[0] = toByte(c.r);
        p[1] = toByte(c.g);
        p[2] = toByte(c.b);
        p[3] = toByte(c.a);
      }
      if (stats) {
        stats->samplesSkipped += packet.stats.samplesSkipped;
        stats->samplesInterpolated += packet.stats.samplesInterpolated;
        stats->samplesContributing += packet.stats.samplesContributing;
        stats->raysEndedEarly += packet.stats.raysEndedEarly;
      }
    }
  }
}

// The packet's rays one lane at a time, for a projective index transform (PixelRays::at
// falls back to pixelRay there): the same rays, grids and lanes as kernels::setupPacket.
void RayCaster::setupLanes(const kernels::PacketPixels& pixels, Ray* rays, kernels::RayPacket& packet) const {
  for (int l = 0; l < pixels.count; ++l) {
    Ray& ray = rays[l];
    ray = Ray{};
    if (pixels.limit[l] < 0) continue;
    ray = st_->rays.at(static_cast<int>(pixels.px[l]), static_cast<int>(pixels.py[l]), pixels.limit[l]);
    ray.sampleOffset = static_cast<float>(pixels.offset[l]);
    if (!ray.hit()) continue;
    // Sample k < steps at o + k d: compositing on the midpoint grid, the projections and iso
    // at t0 + k dt (their last sample, at t1, stays with the scalar code).
    Vec3 o;
    long long steps;
    if (pixels.midpoint) {
      const detail::MidpointGrid grid(ray.tNear, ray.tFar, pixels.step, ray.sampleOffset);
      o = ray.at(grid.at(0));
      steps = grid.n;
    } else {
      o = ray.at(ray.tNear);
      steps = detail::EndpointGrid(ray.tNear, ray.tFar, pixels.step).n + 1;
    }
    const Vec3 d = ray.direction * pixels.step;
    packet.ox[l] = static_cast<float>(o.x), packet.oy[l] = static_cast<float>(o.y), packet.oz[l] = static_cast<float>(o.z);
    packet.dx[l] = static_cast<float>(d.x), packet.dy[l] = static_cast<float>(d.y), packet.dz[l] = static_cast<float>(d.z);
    packet.steps[l] = static_cast<std::int32_t>(std::min<long long>(steps, 1 << 30));
  }
}

bool RayCaster::tailVisible(const Ray& ray, const detail::MidpointGrid& grid) const {
  const SideContext& side = st_->front;
  if (!side.skip || side.fineVisible.empty()) return true;
  const Vec3 q = ray.at(grid.at(grid.n));
  Cell c;
  cellOf(q.x, bound_->dims[0], c.i, c.fx);
  cellOf(q.y, bound_->dims[1], c.j, c.fy);
  cellOf(q.z, bound_->dims[2], c.k, c.fz);
  return side.fineVisible[st_->bricks.fineIndex(c.i, c.j, c.k)] != 0;
}

Rgba RayCaster::finishLane(const Ray& ray, kernels::RayPacket& p, int l, RenderStats* stats) const {
  const RenderMode mode = params_.front.mode;
  const double dt = params_.step, t0 = ray.tNear, t1 = ray.tFar;
  const void* s = bound_->sampler(params_.interpolation);
  Accum acc;
  if (mode == RenderMode::Composite || mode == RenderMode::Levoy) {
    const detail::MidpointGrid grid(t0, t1, dt, ray.sampleOffset);
    if (stats) {
      ++stats->rays;
      stats->samplesStepped += static_cast<std::uint64_t>(grid.count());
    }
    acc = {p.r[l], p.g[l], p.b[l], p.a[l]};
    // The shorter last interval, if any, through the scalar integrator (it samples only that),
    // unless its sample lies in a block this side cannot see.
    if (acc.a < st_->front.terminationAlpha && grid.tail && tailVisible(ray, grid)) {
      st_->frontFn(s, st_->frame, st_->front, ray, grid.tailStart(), t1, acc);
    }
    return {acc.r, acc.g, acc.b, acc.a};
  }
  const detail::EndpointGrid grid(t0, t1, dt);
  if (stats) {
    ++stats->rays;
    stats->samplesStepped += static_cast<std::uint64_t>(grid.last() + 1);
  }
  if (mode == RenderMode::Isosurface) {
    // From the sample before the crossing (or the last interval when none was found), the
    // scalar search refines the hit and shades it.
    const double from = grid.at(p.hit[l] >= 0 ? p.before[l] : grid.n);
    if (p.hit[l] >= 0 || p.steps[l] > 0) st_->frontFn(s, st_->frame, st_->front, ray, std::max(t0, from), t1, acc);
    return {acc.r, acc.g, acc.b, acc.a};
  }
  const bool max = mode == RenderMode::Mip;
  float best = p.extreme[l];
  bool found = p.found[l] != 0;
  if (grid.tail) { // the sample at t1
    const float v = bound_->valueAt(params_.interpolation, ray.at(t1));
    if (max ? v > best : v < best) {
      best = v;
      found = true;
    }
  }
  if (!found) return {};
  const Rgba& e = params_.front.transfer.lookup(best);
  acc.under(e.r * e.a, e.g * e.a, e.b * e.a, e.a);
  return {acc.r, acc.g, acc.b, acc.a};
}

} // namespace voxlab::core
