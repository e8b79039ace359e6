#pragma once
// What the SIMD kernels read and write, as plain data: the bricked volume and its block tables,
// one side's tables (transfer function, shading), and a packet of rays, one ray per vector
// lane (a 4 x N/4 block of pixels, so neighbouring lanes read neighbouring voxels). The ray
// caster fills these once per frame and per packet; the kernels (one file per mode, compiled
// for every SIMD target and picked at run time) never see a RayCaster, a Ray or a virtual call.
// Private to renderers/core.
#include <cstdint>

#include "core/RenderStats.h"
#include "core/Volume.h"

namespace voxlab::core {
struct ClipRegion;
}
namespace voxlab::core::kernels {

constexpr int kMaxLanes = 16; // AVX-512 with float lanes; AVX2 uses 8, SSE4 and the fallback 4

// The ray caster's bricked copy (BrickedVolume): 16^3-cell bricks stored as 17^3 voxels.
struct VolumeLayout {
  const void* data = nullptr; // BrickedVolume's voxels, padded so 4-byte gathers stay inside
  ScalarKind kind = ScalarKind::UInt8;
  std::int32_t strideY = 0, strideZ = 0; // in bricks
  // A stored value v stands for v * valueScale + valueOffset: 1 and 0 except for a float
  // volume read through its 16-bit copy (kind UInt16; RayCaster's packed copy).
  float valueScale = 1.0f, valueOffset = 0.0f;
  float hi[3] = {0, 0, 0};               // largest position per axis (n - 1)
  std::int32_t last[3] = {0, 0, 0};      // last cell per axis
};

// Per-frame, per-side block tables for empty-space skipping (BrickGrid's two levels). Visibility
// bytes are padded by three so a 4-byte gather of the last one stays inside.
struct BlockTables {
  const std::uint8_t* coarseVisible = nullptr; // per 8^3-cell brick; null: no skipping
  const std::uint8_t* fineVisible = nullptr;   // per 4^3-cell block
  const float* coarseBound = nullptr; // projections: the brick's maximum (MIP) or minimum (MinIP)
  const float* fineBound = nullptr;
  // A macro level of 32^3-cell blocks, looked at only where a brick is empty, for long jumps.
  const std::uint8_t* macroVisible = nullptr;
  const float* macroBound = nullptr;
  // The finest level, a 16-bit word per 2^3-cell block with a bit per cell (composite and
  // Levoy; RayCaster::buildMicroLevel): a lane whose cell cannot be seen is not interpolated,
  // and where no lane's block can be seen the packet jumps by the empty cube around each
  // lane's block that the word gives. Null: not used (the 4^3, brick and macro levels are).
  const std::uint16_t* microVisible = nullptr;
  // With microVisible: per 4^3-cell block (the fine level's order) and direction octant (bit 0:
  // x falls, 1: y, 2: z; octant o's table at o * octantBlocks), the side in 4^3 blocks of the
  // empty cube ahead (octantCubes). Padded by three bytes. Null: not used.
  const std::uint8_t* octantCubes = nullptr;
  std::int32_t octantBlocks = 0;
  const float* microBound = nullptr; // projections: the block's maximum (MIP) or minimum (MinIP)
  std::int32_t microX = 1, microY = 1;
  std::int32_t coarseX = 1, coarseY = 1; // bricks per row / per slice row count
  std::int32_t fineX = 1, fineY = 1;
  std::int32_t macroX = 1, macroY = 1;
};

// Bricked gradients as GradientVolume stores them: four packed bytes per voxel, same bricks.
struct GradientLayout {
  const std::uint32_t* data = nullptr;
  float scale = 0; // GradientVolume::decodeScale()
};

struct TransferLanes { // a TransferTable for the kernels
  // Per entry two words: the opacity's float bits, then r | g << 10 | b << 20 (each 0..1023).
  const std::uint32_t* aRgb = nullptr;
  float lo = 0, scale = 0, last = 0, pre = 1; // TransferTable's lookupLo/Scale/Last/Pre
};

struct ShadingParams {
  float normalFromIndex[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  float toLight[3] = {0, 0, 1};
  float ambient = 0.1f, diffuse = 0.7f, specular = 0.2f;
  const float* highlight = nullptr; // HeadlightShader's table, kHighlight + 1 entries
  std::int32_t highlightSize = 0;
  float flat2 = 0; // squared magnitude below which a sample is lit as facing the light
};

struct LevoyLanes {
  float base = 0, radius = 0, apexAlpha = 0, maxGradient = 0;
  float r = 1, g = 1, b = 1;
  const float* stepAlpha = nullptr; // per-unit opacity (0..1 in lutSize entries) -> per step
  std::int32_t lutSize = 0;
  // Per 4^3-cell block (BlockTables' fine level): the largest half-width a sample there can
  // have (value units). Null: the radius bounds every block.
  const float* fineHalf = nullptr;
  // Bits 2-7 of a visible 2^3 block's word in BlockTables::microVisible: the largest half-width
  // there, in 63rds of the radius, rounded up (63: the radius). Used instead of fineHalf.
  bool microHalf = false;
};

struct KernelFrame {
  VolumeLayout volume;
  GradientLayout gradients;
  BlockTables blocks;
  TransferLanes transfer;
  ShadingParams shading;
  LevoyLanes levoy;
  float isoValue = 0;
  float earlyTerminationAlpha = 0.99f;
  bool shade = false;
  bool shadeAtVoxels = false; // light each corner's normal and weight the factors (RenderParams)
};

// One ray per lane. Sample k of lane l sits at o[l] + k d[l] (index space); samples
// k < steps[l] belong to the kernel, anything after them (a shorter last interval, the
// segment's end point) stays with the scalar code.
struct alignas(64) RayPacket {
  float ox[kMaxLanes], oy[kMaxLanes], oz[kMaxLanes];
  float dx[kMaxLanes], dy[kMaxLanes], dz[kMaxLanes];
  std::int32_t steps[kMaxLanes];
  // Compositing: premultiplied colour and opacity accumulated so far (in and out).
  float r[kMaxLanes], g[kMaxLanes], b[kMaxLanes], a[kMaxLanes];
  // Projections: the running extreme (in and out) and whether any sample set it.
  float extreme[kMaxLanes];
  std::int32_t found[kMaxLanes];
  // Projections: a guess at each lane's final extreme (from its neighbours; -inf for MIP and
  // +inf for MinIP where there is none). The result does not depend on it, only the work: a
  // lane first skips every block that cannot beat the guess, and starts again without it where
  // no sample did.
  float guess[kMaxLanes];
  // Iso: the first sample at or past the crossing (-1: none) and the sample before it.
  std::int32_t hit[kMaxLanes], before[kMaxLanes];
  RenderStats stats;
};

// PixelRays' affine set-up as the ray set-up kernel reads it: for the near and the far plane,
// the homogeneous world (x, y, z, w) and index (x, y, z) coordinates of a pixel's point are
// base + px dx + py dy.
struct PixelPlanes {
  double base[2][7], dx[2][7], dy[2][7];
  double lo[3] = {0, 0, 0}; // the box rays are clipped to: [0, n - 1] per axis, or the crop
  double hi[3];             // (ClipRegion: lo <= hi, both finite)
  int planeCount = 0;       // clipping planes (x.n + d >= 0 kept), index space
  double planes[6][4];
};

// One packet's pixels for the ray set-up, per lane. A lane with a negative limit gets no ray.
struct PacketPixels {
  double px[kMaxLanes], py[kMaxLanes];
  double limit[kMaxLanes];  // world distance from the near plane where the ray ends (depth)
  double offset[kMaxLanes]; // where compositing samples sit within their step (jitter)
  double step = 1;          // world units
  bool midpoint = true;     // compositing's midpoint grid, else the projections' endpoint grid
  int count = 0;            // lanes
};

// The packet's rays exactly as PixelRays::at makes them (same operations, same order, so the
// same bits), for the scalar code that finishes each lane.
struct alignas(64) RayLanes {
  double ox[kMaxLanes], oy[kMaxLanes], oz[kMaxLanes], dx[kMaxLanes], dy[kMaxLanes], dz[kMaxLanes];
  double wox[kMaxLanes], woy[kMaxLanes], woz[kMaxLanes], wdx[kMaxLanes], wdy[kMaxLanes], wdz[kMaxLanes];
  double tNear[kMaxLanes], tFar[kMaxLanes];
};

// Every lane's ray (PixelRays::at with the box clip), and the packet's first sample position,
// step and sample count on that ray's grid (what renderTilePackets did per lane before).
void setupPacket(const PixelPlanes& planes, const PacketPixels& pixels, RayLanes& rays, RayPacket& packet);
// The box and planes of clipToRegion into `planes`; false when the box is empty on some axis
// (the caller then sets rays up the scalar way, which empties them).
bool setClipRegion(PixelPlanes& planes, const ClipRegion& region, const int dims[3]);

// The kernels, dispatched to the best SIMD target the CPU has. Each handles all four scalar
// kinds with trilinear sampling of the bricked copy.
int lanes(); // rays per packet on the chosen target
void compositePacket(const KernelFrame& frame, RayPacket& packet);
void levoyPacket(const KernelFrame& frame, RayPacket& packet);
void projectionPacket(const KernelFrame& frame, RayPacket& packet, bool maximum);
void isoPacket(const KernelFrame& frame, RayPacket& packet);

// The target the kernels run on ("AVX3", "AVX2", "SSE4", "EMU128"), and for tests: every
// target this binary has that the CPU supports, and forcing one of them (0: back to the best).
const char* targetName();
std::int64_t compiledTargets();
void forceTarget(std::int64_t target);

} // namespace voxlab::core::kernels
