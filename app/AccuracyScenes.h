#pragma once
// Which scenes `voxlab bench accuracy` studies: a data set, a mode and whether the cutting
// plane is on. The default run covers the scientific volume (Marschner-Lobb, generated), the
// head CT and an MRI (Debian's mricron-data), each in composite, iso and MIP, plus the head CT
// composited behind a cutting plane (AccuracyCutPlane.h); a file that is not installed is left
// out.
#include <string>
#include <vector>

namespace voxlab {

struct AccuracyScene {
  std::string input;        // loadVolume's source
  std::string modalityHint; // for files that do not say (NIfTI): picks the preset
  std::string mode;         // composite, iso or mip
  bool cutPlane = false;    // the study's cutting plane (AccuracyCutPlane.h)
  // What keeps the default run under 10 minutes: the costly scenes take fewer variants and a
  // cheaper reference than the run's (0: the run's).
  bool quick = false, light = false; // the variant set (accuracyVariants)
  int maxRefSupersample = 0;         // at most this many reference rays per pixel along each axis
  double minRefStepScale = 0;        // the reference step at least this fraction of a quarter voxel
  // The scene's name in the tables and file names: the mode, "composite-cut" with the plane.
  std::string label() const { return cutPlane ? mode + "-cut" : mode; }
};

// The MRI of the default run: the Colin27 T1 template of mricron-data (181x217x181, 1 mm).
std::string defaultMriPath();

// The default run's scenes, in order; only inputs that exist. quick: `--quick`'s, one scene per
// data set (Marschner-Lobb composite, the head CT's cut plane, the MRI's MIP) with the light
// variant set, to stay under a minute.
std::vector<AccuracyScene> defaultAccuracyScenes(bool quick = false);

// The scenes of explicit inputs and modes (either may be empty: the default inputs, or the
// modes composite, iso and mip). Modes: composite, iso, mip and composite-cut.
std::vector<AccuracyScene> accuracyScenes(const std::vector<std::string>& inputs, const std::vector<std::string>& modes,
                                          bool quick = false);

// The modality of a built-in sample with this source (SampleVolumes.h), else "".
std::string sampleModality(const std::string& source);

} // namespace voxlab
