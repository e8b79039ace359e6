#include "core/RayCaster.h"
#include "core/RayCasterBound.h"
#include "core/ChebyshevDistance.h"
#include "core/CubicSampler.h"
#include "core/CutPlaneFold.h"

#include "core/ReferenceRender.h"
#include "core/kernels/Packet.h"

#include <algorithm>
#include <limits>
#include <cstring>
#include <cmath>

namespace voxlab::core {

namespace {

template <class S> SegmentFn segmentFor(RenderMode mode, bool shade, SegmentRule rule) {
  if (rule == SegmentRule::PreIntegrated && mode == RenderMode::Composite)
    return shade ? &preIntegratedSegment<S, true> : &preIntegratedSegment<S, false>;
  if (rule == SegmentRule::PreIntegrated && mode == RenderMode::Levoy)
    return shade ? &preIntegratedLevoySegment<S, true> : &preIntegratedLevoySegment<S, false>;
  if (rule == SegmentRule::Adaptive && mode == RenderMode::Composite)
    return shade ? &adaptiveCompositeSegment<S, true> : &adaptiveCompositeSegment<S, false>;
  switch (mode) {
  case RenderMode::Slicer: return &slicerSegment<S>;
  case RenderMode::Mip: return &projectionSegment<S, true>;
  case RenderMode::MinIp: return &projectionSegment<S, false>;
  case RenderMode::Composite: return shade ? &compositeSegment<S, true> : &compositeSegment<S, false>;
  case RenderMode::Isosurface: return shade ? &isoSegment<S, true> : &isoSegment<S, false>;
  case RenderMode::Levoy: return shade ? &levoySegment<S, true> : &levoySegment<S, false>;
  }
  return nullptr;
}

template <typename T> constexpr ScalarKind kindOf() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return ScalarKind::UInt8;
  else if constexpr (std::is_same_v<T, std::int16_t>) return ScalarKind::Int16;
  else if constexpr (std::is_same_v<T, std::uint16_t>) return ScalarKind::UInt16;
  else return ScalarKind::Float32;
}

template <typename T> struct TypedBound final : RayCaster::Bound {
  VolumeView<T> view;
  NearestSampler<T> nearest;
  BrickedVolume<T> bricked;
  BrickedSampler<T> linear;
  BrickedVolume<std::uint16_t> packed; // float volumes only, see packedLayout
  enum class PackedState { Unknown, Built, Unusable } packedState = PackedState::Unknown;
  float packedLo = 0.0f;
  double packedStep = 0.0;
  CubicSampler<T, CubicKernel::BSpline> bspline;
  CubicSampler<T, CubicKernel::CatmullRom> catmullRom;
  void buildGradients(GradientVolume& g, GradientFilter filter) const override { g.build(view, filter); }
  void buildBricks(BrickGrid& b) const override { b.build(view); }
  void microRanges(int dims[3], std::vector<float>& lo, std::vector<float>& hi) const override {
    BrickGrid::microRanges(view, dims[0], dims[1], dims[2], lo, hi);
  }
  void cellVisibility(const GradientVolume* g, const CellTest& canSee, const std::uint8_t* fine, const BrickGrid& grid,
                      int d[3], std::vector<std::uint32_t>& bits, std::vector<float>& pairGradient) const override {
    const int nx = view.nx, ny = view.ny, nz = view.nz;
    d[0] = std::max(1, nx - 1), d[1] = std::max(1, ny - 1), d[2] = std::max(1, nz - 1);
    const std::size_t cells = static_cast<std::size_t>(d[0]) * d[1] * d[2];
    bits.assign(cells / 32 + 2, 0u); // a spare word: the kernels gather whole words
    const int px = (d[0] + 1) / 2, py = (d[1] + 1) / 2, pz = (d[2] + 1) / 2;
    pairGradient.assign(g ? static_cast<std::size_t>(px) * py * pz : 0, 0.0f);
    // The decoded gradient magnitude at a voxel, rounded up a part in a million so that no
    // interpolated gradient in a cell exceeds the largest of its corners.
    auto magnitude = [g](int x, int y, int z) {
      const Gradient v = g->at(x, y, z);
      const float len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
      return len == len ? len * (1.0f + 1e-6f) : INFINITY;
    };
    for (int k = 0; k < d[2]; ++k) {
      const int z0 = k, z1 = std::min(k + 1, nz - 1);
      for (int j = 0; j < d[1]; ++j) {
        const int y0 = j, y1 = std::min(j + 1, ny - 1);
        const T* rows[4] = {view.data + view.offset(0, y0, z0), view.data + view.offset(0, y1, z0),
                            view.data + view.offset(0, y0, z1), view.data + view.offset(0, y1, z1)};
        const std::size_t row = (static_cast<std::size_t>(k) * d[1] + j) * d[0];
        for (int i = 0; i < d[0]; ++i) {
          // A cell lies in its 4^3 block: where that block cannot be seen, neither can the cell.
          if (!fine[grid.fineIndex(i, j, k)]) {
            i |= BrickGrid::kFine - 1;
            continue;
          }
          const int x0 = i, x1 = std::min(i + 1, nx - 1);
          float lo = INFINITY, hi = -INFINITY;
          for (const T* r : rows) {
            for (int x : {x0, x1}) {
              const float v = static_cast<float>(r[x]);
              lo = v < lo ? v : lo; // NaN is ignored by both comparisons
              hi = v > hi ? v : hi;
            }
          }
          float gm = 0.0f;
          // Where the 4^3 bound of the gradients already lets the band reach the range, the
          // corners' own gradients decide.
          if (g && canSee(lo, hi, g->cellBound(i, j, k))) {
            for (int z : {z0, z1})
              for (int y : {y0, y1})
                for (int x : {x0, x1}) gm = std::max(gm, magnitude(x, y, z));
          }
          const std::size_t c = row + i;
          if (!canSee(lo, hi, gm)) continue;
          bits[c >> 5] |= 1u << (c & 31);
          if (g) {
            float& m = pairGradient[(static_cast<std::size_t>(k >> 1) * py + (j >> 1)) * px + (i >> 1)];
            m = std::max(m, gm);
          }
        }
      }
    }
  }
  void buildBricked() override {
    if (bricked.empty()) bricked.build(view);
    linear.b = &bricked;
  }
  std::size_t brickedBytes() const override { return bricked.bytes() + packed.bytes(); }
  template <typename S> static bool layoutOf(const BrickedVolume<S>& b, kernels::VolumeLayout& out) {
    // Offsets are 32-bit: elements (in bytes for 16-bit data).
    if (b.empty() || b.elements() * 2 >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) return false;
    out.data = b.data();
    out.kind = kindOf<S>();
    out.valueScale = 1.0f, out.valueOffset = 0.0f;
    out.strideY = static_cast<std::int32_t>(b.strideY());
    out.strideZ = static_cast<std::int32_t>(b.strideZ());
    for (int a = 0; a < 3; ++a) {
      out.hi[a] = b.hi4()[a];
      out.last[a] = b.lastCell4()[a];
    }
    return true;
  }
  bool layout(kernels::VolumeLayout& out) const override { return layoutOf(bricked, out); }
  // A float volume's 16-bit copy for the packet kernels: half the gathers of a float cell
  // (four 32-bit words a lane instead of four 64-bit pairs). Value v is stored as
  // q = round((v - lo) / step), step = (hi - lo) / 65535, so a sample moves by at most half a
  // step, and the copy serves only frames whose transfer function cannot tell that apart.
  bool packedLayout(kernels::VolumeLayout& out, double maxValueStep) override {
    if constexpr (!std::is_same_v<T, float>) {
      (void)out, (void)maxValueStep;
      return false;
    } else {
      if (packedState == PackedState::Unknown) {
        packedState = PackedState::Unusable;
        const std::size_t n = static_cast<std::size_t>(view.nx) * view.ny * view.nz;
        float lo = INFINITY, hi = -INFINITY;
        bool finite = n > 0;
        for (std::size_t i = 0; i < n && finite; ++i) {
          const float v = view.data[i];
          finite = std::isfinite(v);
          lo = std::min(lo, v), hi = std::max(hi, v);
        }
        if (finite && hi > lo && std::isfinite(static_cast<double>(hi) - lo)) {
          packedLo = lo;
          packedStep = (static_cast<double>(hi) - lo) / 65535.0;
          const double inv = 1.0 / packedStep;
          packed.build(view, [&](float v) {
            return static_cast<std::uint16_t>(std::clamp(std::nearbyint((static_cast<double>(v) - lo) * inv), 0.0, 65535.0));
          });
          packedState = PackedState::Built;
        }
      }
      if (packedState != PackedState::Built || !(packedStep <= maxValueStep) || !layoutOf(packed, out)) return false;
      out.valueScale = static_cast<float>(packedStep);
      out.valueOffset = packedLo;
      return true;
    }
  }
  float valueAt(Interpolation i, Vec3 p) const override {
    switch (i) {
    case Interpolation::Nearest: return nearest(p.x, p.y, p.z);
    case Interpolation::CubicBSpline: return bspline(p.x, p.y, p.z);
    case Interpolation::CatmullRom: return catmullRom(p.x, p.y, p.z);
    default: return TrilinearSampler<T>(view)(p.x, p.y, p.z);
    }
  }
  bool reference(const RenderParams& p, const FrameGeometry& g, float levoyMax, int x0, int y0, int x1, int y1,
                 const ReferenceOptions& o, std::uint8_t* image, int stride) const override {
    return renderReference(view, p, g, levoyMax, x0, y0, x1, y1, o, image, stride);
  }
  const void* sampler(Interpolation i) const override {
    switch (i) {
    case Interpolation::Nearest: return &nearest;
    case Interpolation::CubicBSpline: return &bspline;
    case Interpolation::CatmullRom: return &catmullRom;
    default: return &linear;
    }
  }
  SegmentFn segment(RenderMode mode, Interpolation i, bool shade, SegmentRule pre) const override {
    switch (i) {
    case Interpolation::Nearest: return segmentFor<NearestSampler<T>>(mode, shade, pre);
    case Interpolation::CubicBSpline: return segmentFor<CubicSampler<T, CubicKernel::BSpline>>(mode, shade, pre);
    case Interpolation::CatmullRom: return segmentFor<CubicSampler<T, CubicKernel::CatmullRom>>(mode, shade, pre);
    default: return segmentFor<BrickedSampler<T>>(mode, shade, pre);
    }
  }
};

template <typename T>
std::unique_ptr<RayCaster::Bound> bind(const void* data, const int dims[3], const double spacing[3]) {
  auto b = std::make_unique<TypedBound<T>>();
  b->view.data = static_cast<const T*>(data);
  b->view.nx = dims[0];
  b->view.ny = dims[1];
  b->view.nz = dims[2];
  for (int i = 0; i < 3; ++i) {
    b->view.spacing[i] = spacing[i] > 0 ? spacing[i] : 1.0;
    b->dims[i] = dims[i];
    b->spacing[i] = b->view.spacing[i];
  }
  b->nearest.v = b->view;
  b->bspline.v = b->view;
  b->catmullRom.v = b->view;
  return b;
}

} // namespace

RayCaster::RayCaster() : st_(std::make_unique<Derived>()) {}
RayCaster::~RayCaster() = default;

void RayCaster::setVolume(ScalarKind kind, const void* data, const int dims[3],
                          const double spacing[3], std::uint64_t version) {
  // The mapper binds every frame: keep the bound volume (and its bricked copy) when nothing
  // about the data changed.
  // Derived data also depends on the geometry: a new size or spacing under the same version
  // must not reuse gradients or bricks of the old one.
  bool sameGeometry = static_cast<bool>(bound_);
  for (int i = 0; i < 3 && sameGeometry; ++i) {
    sameGeometry = dims[i] == bound_->dims[i] && (spacing[i] > 0 ? spacing[i] : 1.0) == bound_->spacing[i];
  }
  if (sameGeometry && version == version_ && kind == kind_ && data == data_) {
    return;
  }
  const void* previousData = data_;
  const ScalarKind previousKind = kind_;
  kind_ = kind;
  data_ = data;
  switch (kind) {
  case ScalarKind::UInt8: bound_ = bind<std::uint8_t>(data, dims, spacing); break;
  case ScalarKind::Int16: bound_ = bind<std::int16_t>(data, dims, spacing); break;
  case ScalarKind::UInt16: bound_ = bind<std::uint16_t>(data, dims, spacing); break;
  case ScalarKind::Float32: bound_ = bind<float>(data, dims, spacing); break;
  }
  if (version != version_ || !sameGeometry || data != previousData || kind != previousKind) {
    gradientsValid_ = bricksValid_ = false;
  }
  version_ = version;
}

bool RayCaster::hasVolume() const { return static_cast<bool>(bound_); }

void RayCaster::prepareSide(bool back) {
  SideContext& ctx = back ? st_->back : st_->front;
  const SideParams& p = back ? params_.back : params_.front;
  const SidePlan& plan = back ? plan_.back : plan_.front;
  ctx.params = &p;
  // Without opacity correction the table's per-unit opacity is used per sample, whatever the
  // step (the accuracy study's "naive" knob).
  ctx.stepTable = params_.opacityCorrection ? p.transfer.correctedForStep(params_.step, params_.unitDistance)
                                            : p.transfer;
  const std::vector<Rgba>& entries = ctx.stepTable.entries();
  ctx.planeARgb.resize(2 * entries.size());
  auto ten = [](float c) { return static_cast<std::uint32_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 1023.0f)); };
  for (std::size_t i = 0; i < entries.size(); ++i) {
    std::memcpy(&ctx.planeARgb[2 * i], &entries[i].a, sizeof(float));
    ctx.planeARgb[2 * i + 1] = ten(entries[i].r) | (ten(entries[i].g) << 10) | (ten(entries[i].b) << 20);
  }
  if (plan.preIntegrated && p.mode == RenderMode::Composite) { // Levoy's integral is closed-form
    ctx.preIntegrated.build(p.transfer, params_.step, params_.unitDistance, params_.opacityCorrection);
    plan_.preIntegrationBuildMs = std::max(plan_.preIntegrationBuildMs, ctx.preIntegrated.lastBuildMs());
  }
  ctx.maxGradient = 0.0f;
  if (gradientsValid_ && p.mode == RenderMode::Levoy) {
    // Levoy's triangle is scaled by the largest gradient the frame can see, which depends on
    // the normal matrix (a scaled prop or camera); cached until that matrix changes.
    if (!levoyMaxValid_ || std::memcmp(levoyMaxMatrix_.m, st_->frame.normalFromIndex.m, sizeof levoyMaxMatrix_.m) != 0) {
      levoyMax_ = st_->gradients.maxMagnitude(st_->frame.normalFromIndex);
      levoyMaxMatrix_ = st_->frame.normalFromIndex;
      levoyMaxValid_ = true;
    }
    ctx.maxGradient = levoyMax_;
  }
  ctx.skip = plan.emptySpaceSkipping && bricksValid_;
  ctx.terminationAlpha = plan.earlyTermination ? params_.earlyTerminationAlpha : 2.0f;
  if (plan.shading) ctx.shader.setup(p.lighting);
  if (p.mode == RenderMode::Levoy) {
    ctx.levoyStepAlpha.resize(SideContext::kLevoyLut);
    const double e = params_.opacityCorrection && params_.unitDistance > 0 ? params_.step / params_.unitDistance : 1.0;
    for (int i = 0; i < SideContext::kLevoyLut; ++i) {
      const double a = static_cast<double>(i) / (SideContext::kLevoyLut - 1);
      ctx.levoyStepAlpha[static_cast<std::size_t>(i)] = a >= 1.0 ? 1.0f : static_cast<float>(1.0 - std::pow(1.0 - a, e));
    }
  }
  if (!ctx.skip || p.mode == RenderMode::Mip || p.mode == RenderMode::MinIp) {
    ctx.visible.clear(); // projections test the brick range against the running extreme instead
    ctx.visibilityKey = 0;
    return;
  }
  // The tables depend on the bricks, the mode's parameters and which transfer entries are
  // visible: rebuilt only when one of those changes (millions of blocks on a CT).
  std::uint64_t key = 1469598103934665603ull;
  auto mix = [&key](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) key = (key ^ b[i]) * 1099511628211ull;
  };
  mix(&brickBuilds_, sizeof brickBuilds_);
  mix(&p.mode, sizeof p.mode);
  if (p.mode == RenderMode::Isosurface) mix(&p.iso.value, sizeof p.iso.value);
  if (p.mode == RenderMode::Levoy) {
    const float l[3] = {p.levoy.baseIntensity, p.levoy.radius, p.levoy.color.a};
    mix(l, sizeof l);
  }
  if (p.mode == RenderMode::Composite) {
    const double range[2] = {ctx.stepTable.lo(), ctx.stepTable.hi()};
    mix(range, sizeof range);
    for (const Rgba& e : entries) {
      const unsigned char seen = e.a > 0.0f ? 1 : 0;
      mix(&seen, 1);
    }
  }
  // Levoy: a sample contributes only within half-width radius g / G of the apex value, where
  // g, its world gradient magnitude, is at most |normalFromIndex|_F times the block's index
  // gradient bound (interpolation never exceeds the largest corner).
  const bool levoy = p.mode == RenderMode::Levoy;
  const BrickGrid& bg = st_->bricks;
  double frobenius = 0.0;
  for (double m : st_->frame.normalFromIndex.m) frobenius += m * m;
  const float gradientScale = levoy && ctx.maxGradient > 0.0f && p.levoy.radius > 0.0f
                                  ? static_cast<float>(p.levoy.radius * std::sqrt(frobenius) / ctx.maxGradient)
                                  : 0.0f;
  if (levoy) {
    mix(&gradientScale, sizeof gradientScale);
    if (!st_->gradientBoundsValid) {
      st_->gradientFine = st_->gradients.blockMaxima(2, bg.fineX(), bg.fineY(), bg.fineZ());
      st_->gradientCoarse = st_->gradients.blockMaxima(3, bg.bx(), bg.by(), bg.bz());
      st_->gradientMacro = st_->gradients.blockMaxima(5, bg.macroX(), bg.macroY(), bg.macroZ());
      st_->gradientBoundsValid = true;
      ++levoyBoundBuilds_;
    }
    mix(&levoyBoundBuilds_, sizeof levoyBoundBuilds_);
  }
  // Only the packet kernels read the micro level (no cut plane, trilinear, SIMD on).
  const bool packets = !plan_.cutPlane && params_.simdKernels && params_.interpolation == Interpolation::Trilinear &&
                       params_.gradientFilter != GradientFilter::FilterDerivative;
  mix(&packets, sizeof packets);
  if (key == ctx.visibilityKey && !ctx.visible.empty()) return;
  ctx.visibilityKey = key;
  auto canSee = [&](float lo, float hi, const std::vector<float>& gradient, std::size_t b) {
    switch (p.mode) {
    case RenderMode::Composite: return ctx.stepTable.anyOpacity(lo, hi);
    case RenderMode::Isosurface: return lo <= p.iso.value && p.iso.value <= hi;
    case RenderMode::Levoy: {
      const float half = gradientScale * gradient[b];
      return p.levoy.color.a > 0.0f && lo <= p.levoy.baseIntensity + half && hi >= p.levoy.baseIntensity - half;
    }
    default: return true;
    }
  };
  ctx.visible.resize(bg.count());
  for (std::size_t b = 0; b < bg.count(); ++b) {
    ctx.visible[b] = canSee(bg.minimum(b), bg.maximum(b), st_->gradientCoarse, b) ? 1 : 0;
  }
  ctx.fineVisible.resize(bg.fineCount());
  for (std::size_t b = 0; b < bg.fineCount(); ++b) {
    ctx.fineVisible[b] = canSee(bg.fineMinimum(b), bg.fineMaximum(b), st_->gradientFine, b) ? 1 : 0;
  }
  ctx.macroVisible.resize(bg.macroCount());
  for (std::size_t b = 0; b < bg.macroCount(); ++b) {
    ctx.macroVisible[b] = canSee(bg.macroMinimum(b), bg.macroMaximum(b), st_->gradientMacro, b) ? 1 : 0;
  }
  ctx.microVisible.clear();
  ctx.octantCubes.clear();
  if (!back && packets && (p.mode == RenderMode::Composite || levoy)) buildMicroLevel(ctx, p, gradientScale);
  ctx.everyFineVisible = std::all_of(ctx.fineVisible.begin(), ctx.fineVisible.end(), [](std::uint8_t v) { return v != 0; });
  // Levoy's half-width per 4^3 block, for the kernels that do not read the micro level's own
  // (no micro level, or every 4^3 block visible, so no table is read: RayCasterPackets).
  ctx.levoyFineHalf.clear();
  if (levoy && (ctx.microVisible.empty() || ctx.everyFineVisible)) {
    ctx.levoyFineHalf.resize(bg.fineCount());
    for (std::size_t b = 0; b < bg.fineCount(); ++b) ctx.levoyFineHalf[b] = gradientScale * st_->gradientFine[b];
  }
  // Three spare bytes: the SIMD kernels read a flag as a 4-byte gather.
  for (auto* flags : {&ctx.visible, &ctx.fineVisible, &ctx.macroVisible}) flags->resize(flags->size() + 3, 0);
  if (!ctx.microVisible.empty()) ctx.microVisible.resize(ctx.microVisible.size() + 2, 0);
}

// The 2^3-cell level the packet kernels read for composite and Levoy, one 16-bit word per
// block (SideContext::microVisible). Bits 8-15: whether each of its 8 cells can be seen (the
// cell's corner range, and for Levoy their largest gradient); bit 0: any of them. Bits 2-7:
// for a block that cannot be seen, how many blocks around it on every side cannot either (its
// Chebyshev distance to the nearest visible one, less 1, at most 63), how far the kernels may
// jump from it; for Levoy in a block that can, the largest half-width of its samples in 63rds
// of the radius, rounded up (LevoyLanes::microHalf).
void RayCaster::buildMicroLevel(SideContext& ctx, const SideParams& p, float gradientScale) {
  const bool levoy = p.mode == RenderMode::Levoy;
  std::vector<std::uint32_t> cells;
  std::vector<float> gradient; // Levoy: per block, the largest gradient of its visible cells
  int cd[3];
  bound_->cellVisibility(levoy ? &st_->gradients : nullptr,
                         [&](float lo, float hi, float g) {
                           if (!levoy) return ctx.stepTable.anyOpacity(lo, hi);
                           float half = gradientScale * g;
                           if (half != half) half = INFINITY; // a NaN gradient: no bound
                           return p.levoy.color.a > 0.0f && lo <= p.levoy.baseIntensity + half &&
                                  hi >= p.levoy.baseIntensity - half;
                         },
                         ctx.fineVisible.data(), st_->bricks, cd, cells, gradient);
  int* md = ctx.microDims;
  for (int a = 0; a < 3; ++a) md[a] = (cd[a] + 1) / 2;
  const std::size_t blocks = static_cast<std::size_t>(md[0]) * md[1] * md[2];
  ctx.microVisible.assign(blocks, 0);
  std::size_t c = 0;
  for (int k = 0; k < cd[2]; ++k)
    for (int j = 0; j < cd[1]; ++j)
      for (int i = 0; i < cd[0]; ++i, ++c) {
        if (!(cells[c >> 5] >> (c & 31) & 1u)) continue;
        const std::size_t b = (static_cast<std::size_t>(k >> 1) * md[1] + (j >> 1)) * md[0] + (i >> 1);
        ctx.microVisible[b] = static_cast<std::uint16_t>(ctx.microVisible[b] | 1u | (1u << (8 + (i & 1) + 2 * (j & 1) + 4 * (k & 1))));
      }
  std::vector<std::uint8_t> seen(blocks);
  for (std::size_t b = 0; b < blocks; ++b) seen[b] = ctx.microVisible[b] & 1;
  const std::vector<std::uint8_t> distance = chebyshevDistance(seen, md[0], md[1], md[2], 64);
  const int fd[3] = {(md[0] + 1) / 2, (md[1] + 1) / 2, (md[2] + 1) / 2}; // BrickGrid's fine level
  std::vector<std::uint8_t> fineSeen(static_cast<std::size_t>(fd[0]) * fd[1] * fd[2], 0);
  for (int k = 0; k < md[2]; ++k)
    for (int j = 0; j < md[1]; ++j)
      for (int i = 0; i < md[0]; ++i)
        if (seen[(static_cast<std::size_t>(k) * md[1] + j) * md[0] + i]) fineSeen[(static_cast<std::size_t>(k / 2) * fd[1] + j / 2) * fd[0] + i / 2] = 1;
  ctx.octantCubes = octantCubes(fineSeen, fd[0], fd[1], fd[2], 255);
  ctx.octantCubes.resize(ctx.octantCubes.size() + 3, 0); // a 4-byte gather of the last one stays inside
  for (std::size_t b = 0; b < blocks; ++b) {
    int high = 0;
    if (!seen[b]) {
      high = distance[b] - 1;
    } else if (levoy) {
      const double half = static_cast<double>(gradientScale) * gradient[b], radius = p.levoy.radius;
      high = radius > 0.0 && half < radius ? static_cast<int>(std::ceil(half / radius * 63.0 * (1.0 + 1e-6))) : 63;
      high = std::clamp(high, 0, 63);
    }
    ctx.microVisible[b] = static_cast<std::uint16_t>(ctx.microVisible[b] | (high << 2));
  }
}

void RayCaster::prepare(const RenderParams& params, const FrameGeometry& geometry) {
  params_ = params;
  if (!(params_.step > 0.0)) params_.step = 1.0;
  if (!(params_.unitDistance > 0.0)) params_.unitDistance = 1.0;
  geometry_ = geometry;
  const bool folded = foldCutPlane(params_, geometry_); // a plane with an empty side only clips
  plan_ = makePlan(params_);
  plan_.cutPlaneClips = folded;
  if (!bound_) return;
  // The filter's derivative still keeps a central-difference volume: Levoy's largest gradient
  // and the empty-space bounds come from it.
  const GradientFilter stored = params_.gradientFilter == GradientFilter::Sobel ? GradientFilter::Sobel : GradientFilter::Central;
  if (plan_.gradientVolume && gradientsValid_ && st_->gradients.filter() != stored) {
    gradientsValid_ = false; // another estimator asked for
  }
  if (plan_.gradientVolume && !gradientsValid_) {
    levoyMaxValid_ = false;
    st_->gradientBoundsValid = false;
    bound_->buildGradients(st_->gradients, stored);
    gradientsValid_ = true;
    ++gradientBuilds_;
  }
  if (params_.interpolation == Interpolation::Trilinear) {
    bound_->buildBricked(); // kept with the bound volume, rebuilt when setVolume() rebinds
  }
  if (plan_.brickGrid && !bricksValid_) {
    bound_->buildBricks(st_->bricks);
    bricksValid_ = true;
    ++brickBuilds_;
    st_->gradientBoundsValid = false;
    st_->microBoundValid = false;
  }
  st_->frame = FrameContext{};
  st_->frame.gradients = gradientsValid_ ? &st_->gradients : nullptr;
  st_->frame.bricks = bricksValid_ ? &st_->bricks : nullptr;
  st_->frame.setNormalFromIndex(geometry_.normalFromIndex);
  st_->frame.step = params_.step;
  st_->frame.unitDistance = params_.unitDistance;
  st_->frame.opacityCorrection = params_.opacityCorrection;
  st_->frame.filterDerivative = params_.gradientFilter == GradientFilter::FilterDerivative;
  st_->frame.shadeAtVoxels = plan_.front.litAtVoxels || plan_.back.litAtVoxels;
  st_->frame.adaptiveStep = params_.adaptiveStep;
  for (int i = 0; i < 3; ++i) st_->frame.dims[i] = bound_->dims[i];
  // The slicer's plane: through the volume centre, facing the camera along the centre ray.
  const Ray centre = pixelRay(geometry_, geometry_.viewportWidth / 2 - geometry_.originX,
                              geometry_.viewportHeight / 2 - geometry_.originY, bound_->dims);
  st_->frame.sliceNormal = centre.worldDirection;
  for (int a = 0; a < 3; ++a) st_->frame.toLight[a] = static_cast<float>(-centre.worldDirection[a]);
  st_->frame.sliceCenter = geometry_.worldCenter;
  st_->rays = PixelRays(geometry_, bound_->dims);
  prepareSide(false);
  st_->frontFn = bound_->segment(params_.front.mode, params_.interpolation, plan_.front.shading, segmentRule(plan_.front));
  if (plan_.cutPlane) {
    prepareSide(true);
    st_->backFn = bound_->segment(params_.back.mode, params_.interpolation, plan_.back.shading, segmentRule(plan_.back));
  }
  packets_ = preparePackets();
}

Ray RayCaster::pixel(int px, int py) const {
  return bound_ ? st_->rays.at(px, py) : pixelRay(geometry_, px, py, st_->frame.dims);
}

Rgba RayCaster::castRay(const Ray& ray) const {
  Accum acc;
  if (!bound_ || !ray.hit()) return {};
  const void* s = bound_->sampler(params_.interpolation);
  if (!plan_.cutPlane) {
    double t0 = ray.tNear, t1 = ray.tFar;
    if (plan_.cutPlaneClips) {
      // The folded plane (the frame's last clip plane), for rays not set up by pixel(): the
      // same operations as clipToRegion's, so a pixel's ray, clipped already, is unchanged.
      const double* q = geometry_.clip.planes[geometry_.clip.planeCount - 1];
      const double s0 = ((q[0] * ray.origin[0] + q[1] * ray.origin[1]) + q[2] * ray.origin[2]) + q[3];
      const double rate = (q[0] * ray.direction[0] + q[1] * ray.direction[1]) + q[2] * ray.direction[2];
      if (rate == 0.0 && !(s0 >= 0.0)) return {};
      if (rate > 0.0) t0 = std::max(t0, -s0 / rate);
      if (rate < 0.0) t1 = std::min(t1, -s0 / rate);
      if (!(t0 <= t1)) return {};
    }
    st_->frontFn(s, st_->frame, st_->front, ray, t0, t1, acc);
    return {acc.r, acc.g, acc.b, acc.a};
  }
  const PlaneSplit split = splitAtPlane(ray, params_.plane);
  for (int i = 0; i < split.count; ++i) {
    // A ray the front segment made opaque does not continue behind the plane.
    if (split.t1[i] < split.t0[i] || (i > 0 && acc.a >= (split.front[0] ? st_->front : st_->back).terminationAlpha)) continue;
    if (split.front[i]) st_->frontFn(s, st_->frame, st_->front, ray, split.t0[i], split.t1[i], acc);
    else st_->backFn(s, st_->frame, st_->back, ray, split.t0[i], split.t1[i], acc);
  }
  return {acc.r, acc.g, acc.b, acc.a};
}

std::vector<RayCaster::ProbeSample> RayCaster::probe(const Ray& ray, std::size_t maxSamples) const {
  std::vector<ProbeSample> out;
  if (!bound_ || !ray.hit()) return out;
  const Vec3 n = params_.plane.normal;
  const double nl = length(n);
  const Vec3 un = nl > 0 ? n * (1.0 / nl) : Vec3{0, 0, 1};
  Accum acc;
  for (double t = ray.tNear + 0.5 * st_->frame.step; t <= ray.tFar && out.size() < maxSamples; t += st_->frame.step) {
    const bool front = !plan_.cutPlane || dot(ray.worldOrigin + ray.worldDirection * t - params_.plane.point, un) >= 0.0;
    const SideContext& side = front ? st_->front : st_->back;
    ProbeSample s;
    s.t = t;
    s.value = bound_->valueAt(params_.interpolation, ray.at(t));
    if (!std::isnan(s.value)) {
      const Rgba& e = side.stepTable.lookup(s.value);
      s.opacity = e.a;
      acc.under(e.r * e.a, e.g * e.a, e.b * e.a, e.a);
    }
    s.r = acc.r, s.g = acc.g, s.b = acc.b, s.a = acc.a;
    out.push_back(s);
  }
  return out;
}

bool RayCaster::renderReferenceTile(const ReferenceOptions& options, int x0, int y0, int x1, int y1,
                                    std::uint8_t* image, int stride) const {
  if (!bound_) return false;
  const float levoyMax = plan_.gradientVolume && gradientsValid_ ? st_->gradients.maxMagnitude(st_->frame.normalFromIndex) : 0.0f;
  return bound_->reference(params_, geometry_, levoyMax, x0, y0, x1, y1, options, image, stride);
}

std::size_t RayCaster::derivedBytes() const {
  std::size_t n = bound_ ? bound_->brickedBytes() : 0;
  if (gradientsValid_) n += st_->gradients.bytes();
  if (bricksValid_) n += st_->bricks.bytes();
  n += st_->microBound.size() * sizeof(float);
  for (const SideContext* c : {&st_->front, &st_->back}) n += c->visible.size() + c->fineVisible.size() + c->macroVisible.size() + c->microVisible.size() * sizeof(std::uint16_t) + c->octantCubes.size() +
                                                                 c->levoyFineHalf.size() * sizeof(float);
  return n;
}

void RayCaster::renderTile(int x0, int y0, int x1, int y1, std::uint8_t* image, int stride,
                           RenderStats* stats) const {
  if (packets_) {
    renderTilePackets(x0, y0, x1, y1, image, stride, stats);
    return;
  }
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* row = image + (static_cast<std::size_t>(y) * stride) * 4;
    for (int x = x0; x < x1; ++x) {
      const double limit = depthLimits_ ? depthLimits_[static_cast<std::size_t>(y) * depthStride_ + x] : INFINITY;
      Ray ray = bound_ ? st_->rays.at(x, y, limit) : Ray{};
      ray.sampleOffset = sampleOffsetAt(x + geometry_.originX, y + geometry_.originY, params_.jitter, params_.sampleShift);
      const Rgba c = castRay(ray);
      checkPixel(c);
      if (stats && ray.hit()) {
        ++stats->rays;
        stats->samplesStepped += static_cast<std::uint64_t>((ray.tFar - ray.tNear) / params_.step) + 1;
      }
      std::uint8_t* p = row + static_cast<std::size_t>(x) * 4;
      p[0] = toByte(c.r);
      p[1] = toByte(c.g);
      p[2] = toByte(c.b);
      p[3] = toByte(c.a);
    }
  }
}

} // namespace voxlab::core
