#include "FirstSightLooks.h"

#include "GreyWindow.h"
#include "LevoyFit.h"

#include <cmath>

namespace voxlab {

bool windowedModeUses(const Session& session, TransferChoice choice) {
  for (const SideSettings& s : session.sides) {
    if (isWindowedMode(s.mode) && s.frontTransfer == choice) return true;
  }
  return false;
}

bool levoyTriangleUnplaced(const SideLook& look) {
  return std::isnan(look.levoyBase) && look.levoyRadiusFraction == SideLook{}.levoyRadiusFraction;
}

void FirstSightLooks::presetApplied(const Session& session, std::optional<core::RenderMode> mode) {
  for (int c = 0; c < 2; ++c) {
    slot_[c] = Slot{};
    slot_[c].programmatic = session.transfer[static_cast<std::size_t>(c)];
    slot_[c].programmaticForWindowedMode = mode && isWindowedMode(*mode);
  }
}

void FirstSightLooks::adapt(const Session& before, Session& after, const VolumeInfo& info,
                            const std::function<const GradientHistogram&()>& histogram) {
  for (int c = 0; c < 2; ++c) {
    const auto choice = static_cast<TransferChoice>(c);
    Slot& slot = slot_[c];
    const bool was = windowedModeUses(before, choice), is = windowedModeUses(after, choice);
    TransferFunction& tf = after.tf(choice);
    if (!was && is) {
      // Replaced only when this very edit did not set the function and nobody edited the
      // preset's since (content equal to what the program set).
      const bool unedited = tf == before.tf(choice) && slot.programmatic && tf == *slot.programmatic &&
                            !slot.programmaticForWindowedMode;
      if (unedited) {
        slot.replaced = tf;
        slot.window = greyWindowTransfer(info);
        tf = *slot.window;
      }
    } else if (was && !is) {
      if (slot.replaced && slot.window && tf == *slot.window) tf = *slot.replaced;
      slot.replaced.reset();
      slot.window.reset();
    }
  }
  for (std::size_t i = 0; i < after.sides.size(); ++i) {
    SideSettings& s = after.sides[i];
    if (s.mode != core::RenderMode::Levoy || before.sides[i].mode == core::RenderMode::Levoy ||
        !levoyTriangleUnplaced(s.front) || !histogram) {
      continue;
    }
    const LevoyTriangleFit fit = fitLevoyTriangle(histogram());
    if (!fit.found) continue;
    setLevoyApex(s.front, fit.apex, info.range[0], info.range[1]);
    setLevoyRadius(s.front, fit.radiusFraction);
  }
}

void FirstSightLooks::adaptLoaded(Session& session, const VolumeInfo& info,
                                  const std::function<const GradientHistogram&()>& histogram) {
  Session before = session;
  for (SideSettings& s : before.sides) s.mode = core::RenderMode::Composite;
  adapt(before, session, info, histogram);
}

} // namespace voxlab
