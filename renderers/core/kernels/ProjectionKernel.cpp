// Maximum (and minimum) intensity projection, one ray per lane: the packet form of
// projectionSegment (integrators/Projection.h) for trilinear samples of the bricked copy. A
// trilinear value never leaves its block's range, so a lane whose block cannot beat its
// running extreme is not interpolated, and when no active lane's brick can, the packet jumps
// to the nearest brick face. A guess from neighbouring pixels (RayPacket::guess) lets a lane skip
// more from the start, and never changes its result. Never terminates early.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/ProjectionKernel.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "core/kernels/Sampling-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {

template <typename T, bool Max> void project(const KernelFrame& f, RayPacket& p) {
  const DF df;
  const DI di;
  Rays rays;
  rays.load(df, di, p);
  BrickExit exit;
  exit.init(df, rays);
  const BlockTables& bt = f.blocks;
  VF best = hn::Load(df, p.extreme);
  auto beats = [](VF a, VF b) HWY_ATTR { return Max ? hn::Gt(a, b) : hn::Lt(a, b); }; // NaN never wins
  std::int32_t kEnd = 0;
  maxSteps(di, rays, kEnd);
  RenderStats& st = p.stats;
  // Two passes over the same samples. The first takes every kSeedStride-th sample (where its
  // block can still win) to find a running extreme close to the final one early; the second
  // takes them all, and skips every block that cannot beat what the first found. The first's
  // samples are samples of the second, so the extreme is the same as a single pass's.
  constexpr std::int32_t kSeedStride = 16, kGuessedSeedStride = 64;
  MF won = hn::FirstN(df, 0);  // lanes where a sample beat the running extreme
  VI mainInterpolated = hn::Zero(di); // per lane, in the last second pass: the rest was skipped
  auto march = [&](std::int32_t stride, bool seeding) HWY_ATTR __attribute__((always_inline)) {
    std::uint64_t ignored = 0; // the samples skipped are counted per lane below
    for (std::int32_t k = 0; k < kEnd;) {
      const MF active = hn::RebindMask(df, hn::Lt(hn::Set(di, k), rays.steps));
      rays.at(hn::Set(df, static_cast<float>(k)));
      const Cells c = locate(df, di, f.volume, rays);
      MF look = active;
      if (bt.fineBound) {
        look = hn::And(active, beats(hn::BitCast(df, gatherLanes(di, bt.fineBound, blockIndex<kFineShift>(di, c, bt.fineX, bt.fineY), active)), best));
        if (hn::AllFalse(df, look)) {
          const std::int32_t jump =
              jumpInvisible(df, di, bt, exit, rays, c, active, k, ignored,
                            [&](VI i) HWY_ATTR { return beats(hn::GatherIndex(df, bt.coarseBound, i), best); },
                            [&](VI i) HWY_ATTR { return beats(hn::GatherIndex(df, bt.macroBound, i), best); });
          k += seeding ? stride * std::max<std::int32_t>(1, jump / stride) : jump;
          continue;
        }
        if (bt.microBound) { // the lanes' 2^3 blocks, where their 4^3 blocks can still win
          look = hn::And(look, beats(hn::BitCast(df, gatherLanes(di, bt.microBound, blockIndex<kMicroShift>(di, c, bt.microX, bt.microY), look)), best));
          if (hn::AllFalse(df, look)) {
            k += stride;
            continue;
          }
        }
      }
      const VF v = sampleValue<T>(df, di, f.volume, cellOffset(di, f.volume, c), c, look);
      st.samplesInterpolated += count(df, look);
      if (!seeding) mainInterpolated = hn::Sub(mainInterpolated, hn::VecFromMask(di, hn::RebindMask(di, look)));
      const MF wins = hn::And(look, beats(v, best));
      if (!seeding) st.samplesContributing += count(df, wins);
      best = hn::IfThenElse(wins, v, best);
      won = hn::Or(won, wins);
      k += stride;
    }
  };
  // A guess that beats a lane's incoming extreme stands in for most of the first pass: the lane
  // takes only the samples that beat the guess, skipping every block that cannot. Where one does,
  // the lane's extreme is exact (each sample skipped is at most the guess); where none does, the
  // extreme is at most the guess, and the lane starts again from its incoming extreme without it.
  const VF guess = hn::Load(df, p.guess);
  const MF hasSamples = hn::RebindMask(df, hn::Gt(rays.steps, hn::Zero(di)));
  const MF guessed = bt.fineBound ? hn::And(hasSamples, beats(guess, best)) : hn::FirstN(df, 0);
  const VF incoming = best;
  best = hn::IfThenElse(guessed, guess, best);
  // The first pass, sparser where every lane with samples has a guess (in counts of packet
  // iterations on the bench's scenes, stride 64 there did better than 16 or none).
  if (bt.fineBound) march(hn::AllFalse(df, hn::AndNot(guessed, hasSamples)) ? kGuessedSeedStride : kSeedStride, true);
  march(1, false);
  const MF redo = hn::AndNot(won, guessed);
  if (!hn::AllFalse(df, redo)) {
    best = hn::IfThenElse(redo, incoming, best);
    const auto redoI = hn::RebindMask(di, redo);
    rays.steps = hn::IfThenElseZero(redoI, rays.steps);
    mainInterpolated = hn::IfThenElseZero(hn::Not(redoI), mainInterpolated);
    maxSteps(di, rays, kEnd);
    march(kSeedStride, true);
    march(1, false);
    rays.steps = hn::IfThenElse(redoI, rays.steps, hn::Load(di, p.steps));
  }
  // Every sample of the last second pass that it did not interpolate was skipped.
  const VI skippedPerLane = hn::Sub(hn::Max(rays.steps, hn::Zero(di)), mainInterpolated);
  st.samplesSkipped += static_cast<std::uint64_t>(hn::GetLane(hn::SumOfLanes(di, skippedPerLane)));
  const MF found = hn::Or(hn::RebindMask(df, hn::Ne(hn::Load(di, p.found), hn::Zero(di))), won);
  hn::Store(best, df, p.extreme);
  hn::Store(hn::IfThenElseZero(hn::RebindMask(di, found), hn::Set(di, 1)), di, p.found);
}

void ProjectionPacket(const KernelFrame& f, RayPacket& p, bool maximum) {
  switch (f.volume.kind) {
  case ScalarKind::UInt8: return maximum ? project<std::uint8_t, true>(f, p) : project<std::uint8_t, false>(f, p);
  case ScalarKind::Int16: return maximum ? project<std::int16_t, true>(f, p) : project<std::int16_t, false>(f, p);
  case ScalarKind::UInt16: return maximum ? project<std::uint16_t, true>(f, p) : project<std::uint16_t, false>(f, p);
  case ScalarKind::Float32: return maximum ? project<float, true>(f, p) : project<float, false>(f, p);
  }
}

} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxlab::core::kernels {
HWY_EXPORT(ProjectionPacket);
void projectionPacket(const KernelFrame& frame, RayPacket& packet, bool maximum) {
  HWY_DYNAMIC_DISPATCH(ProjectionPacket)(frame, packet, maximum);
}
} // namespace voxlab::core::kernels
#endif
