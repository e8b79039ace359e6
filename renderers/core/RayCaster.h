#pragma once
// The CPU ray caster: binds a volume, prepares a frame from RenderParams (the plan, derived
// data, per-step tables, one integrator per side) and renders image tiles. prepare() runs on
// one thread; renderTile() may run on many threads at once for disjoint tiles, and every pixel
// is computed independently, so the image does not depend on the tiling or thread count.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/Math.h"
#include "core/Ray.h"
#include "core/RenderParams.h"
#include "core/ReferenceRender.h"
#include "core/RenderPlan.h"
#include "core/RenderStats.h"
#include "core/Volume.h"

namespace voxlab::core {

namespace kernels {
struct RayPacket;
struct PacketPixels;
} // namespace kernels
namespace detail {
struct MidpointGrid;
} // namespace detail

struct SideContext;

class RayCaster {
public:
  RayCaster();
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // The data is not copied and must outlive the frames. Derived data (gradients, bricks) is
  // rebuilt only when `version` (e.g. the image's MTime) or the geometry changes.
  void setVolume(ScalarKind kind, const void* data, const int dims[3], const double spacing[3],
                 std::uint64_t version);
  bool hasVolume() const;

  void prepare(const RenderParams& params, const FrameGeometry& geometry);
  const RenderPlan& plan() const { return plan_; }
  const FrameGeometry& geometry() const { return geometry_; }

  // Pixels [x0, x1) x [y0, y1) relative to the geometry's origin, written as premultiplied
  // RGBA8 at image[(y * stride + x) * 4].
  // `stats`, when given, is added to (one per thread: no locking here).
  void renderTile(int x0, int y0, int x1, int y1, std::uint8_t* image, int stride,
                  RenderStats* stats = nullptr) const;

  // Bytes of what the caster derived from the volume (bricked copy, gradients, block tables),
  // as now allocated.
  std::size_t derivedBytes() const;

  // The converged reference image of the prepared frame (see ReferenceRender.h), same pixel
  // layout as renderTile(); runs on its own threads. Returns false when cancelled.
  bool renderReferenceTile(const ReferenceOptions& options, int x0, int y0, int x1, int y1, std::uint8_t* image,
                           int stride) const;

  // Per-pixel ray lengths (world units from the near plane, row-major over the rendered
  // pixels, `stride` per row) where opaque geometry ends the rays; nullptr for none. The
  // array must outlive renderTile() calls.
  void setDepthLimits(const float* limits, int stride) {
    depthLimits_ = limits;
    depthStride_ = stride;
  }

  // One ray, for tests and the ray probe: premultiplied RGBA in [0, 1].
  Rgba castRay(const Ray& ray) const;

  // The ray probe: the samples a ray takes at the frame's step (t in world units from the
  // near plane), each with its value, its opacity for one step from the side's transfer
  // function, and the colour and opacity accumulated front to back so far (1D transfer
  // function, unshaded, no early termination). Slow (a virtual call per sample); for one
  // ray at a time.
  struct ProbeSample {
    double t = 0;
    float value = 0, opacity = 0;
    float r = 0, g = 0, b = 0, a = 0; // accumulated, premultiplied
  };
  std::vector<ProbeSample> probe(const Ray& ray, std::size_t maxSamples = 100000) const;
  Ray pixel(int px, int py) const;

  // Whether the prepared frame runs on the SIMD packet kernels (core/kernels), one ray per
  // vector lane, or on the scalar integrators (Integrators.h).
  bool usesPackets() const { return packets_; }

  // How often the gradient volume was built: lets tests check the cache.
  int gradientBuilds() const { return gradientBuilds_; }

  struct Bound;   // the volume with its scalar type resolved (RayCasterBound.h)
  struct Derived; // derived data and what prepare() sets up per side (RayCasterBound.h)

private:
  void prepareSide(bool back);
  void buildMicroLevel(SideContext& ctx, const SideParams& p, float gradientScale);
  bool preparePackets();
  void renderTilePackets(int x0, int y0, int x1, int y1, std::uint8_t* image, int stride, RenderStats* stats) const;
  Rgba finishLane(const Ray& ray, kernels::RayPacket& packet, int lane, RenderStats* stats) const;
  void setupLanes(const kernels::PacketPixels& pixels, Ray* rays, kernels::RayPacket& packet) const;
  bool tailVisible(const Ray& ray, const detail::MidpointGrid& grid) const;

  std::unique_ptr<Bound> bound_;
  ScalarKind kind_ = ScalarKind::UInt8;
  const void* data_ = nullptr;
  RenderParams params_;
  RenderPlan plan_;
  FrameGeometry geometry_;
  std::unique_ptr<Derived> st_;
  std::uint64_t gradientVersion_ = 0, brickVersion_ = 0, version_ = 0;
  bool gradientsValid_ = false, bricksValid_ = false;
  int gradientBuilds_ = 0;
  std::uint64_t brickBuilds_ = 0, levoyBoundBuilds_ = 0;
  Mat3 levoyMaxMatrix_;
  float levoyMax_ = 0.0f;
  bool levoyMaxValid_ = false;
  bool packets_ = false;
  const float* depthLimits_ = nullptr;
  int depthStride_ = 0;
};

} // namespace voxlab::core
