// Which SIMD target the kernels run on, chosen once at run time by Highway from what the CPU
// supports; tests force each target in turn.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/Targets.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "core/kernels/Packet.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {
int Lanes() {
  const hwy::HWY_NAMESPACE::ScalableTag<float> df;
  return static_cast<int>(hwy::HWY_NAMESPACE::Lanes(df));
}
std::int64_t Target() { return HWY_TARGET; }
} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxlab::core::kernels {
HWY_EXPORT(Lanes);
HWY_EXPORT(Target);

int lanes() {
  const int n = HWY_DYNAMIC_DISPATCH(Lanes)();
  return n < kMaxLanes ? n : kMaxLanes;
}
const char* targetName() { return hwy::TargetName(HWY_DYNAMIC_DISPATCH(Target)()); }
std::int64_t compiledTargets() { return hwy::SupportedTargets() & HWY_TARGETS; }
void forceTarget(std::int64_t target) { hwy::SetSupportedTargetsForTest(target); }
} // namespace voxlab::core::kernels
#endif
