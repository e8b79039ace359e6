#pragma once
// Defaults that read right on first sight (issue 11, item 3), applied when a side's mode
// changes: MIP, MinIP and the slicer get a grey window from the data (GreyWindow.h) in place
// of a composite preset's function, and Levoy gets its triangle fitted to the histogram
// (LevoyFit.h). Only what the program itself set is replaced: a transfer function the user
// edited, or one a preset made for that mode, stays as it is, and leaving the mode restores
// the function the window replaced when nobody edited the window since.
#include <functional>
#include <optional>

#include "GradientHistogram.h"
#include "Session.h"
#include "VolumeInfo.h"

namespace voxlab {

class FirstSightLooks {
public:
  // A preset (a volume's default one included) has just set both transfer functions; `mode` is
  // the technique it carries (empty: none).
  void presetApplied(const Session& session, std::optional<core::RenderMode> mode);
  // Adapts `after` (the session about to be applied, coming from `before`) to the modes it
  // switches on. `histogram` is called only when a side needs the Levoy fit.
  void adapt(const Session& before, Session& after, const VolumeInfo& info,
             const std::function<const GradientHistogram&()>& histogram);
  // A session applied as given (a saved one opened): its functions count as the user's.
  void sessionApplied() { slot_[0] = slot_[1] = Slot{}; }
  // As adapt() from a session whose sides are all composite: the volume just loaded.
  void adaptLoaded(Session& session, const VolumeInfo& info, const std::function<const GradientHistogram&()>& histogram);

private:
  struct Slot {
    std::optional<TransferFunction> programmatic; // what a preset set
    bool programmaticForWindowedMode = false;     // ... for MIP, MinIP or the slicer: keep it
    std::optional<TransferFunction> replaced, window;
  };
  Slot slot_[2]; // TransferChoice::Front, ::Back
};

// True when some side shows `choice` in front of the plane in MIP, MinIP or the slicer.
bool windowedModeUses(const Session& session, TransferChoice choice);
// Levoy's triangle as the side starts with it: apex and radius not set by anyone.
bool levoyTriangleUnplaced(const SideLook& look);

} // namespace voxlab
