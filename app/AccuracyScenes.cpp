#include "AccuracyScenes.h"

#include "SampleVolumes.h"

namespace voxlab {

namespace {
constexpr const char* kScientific = "generated:marschner-lobb:64";

const SampleVolume* installed(const std::vector<SampleVolume>& samples, const std::string& id) {
  const SampleVolume* s = findSample(samples, id);
  return s && s->available ? s : nullptr;
}

AccuracyScene scene(const std::string& input, const std::string& mode) {
  AccuracyScene s;
  s.input = input;
  s.modalityHint = sampleModality(input);
  s.cutPlane = mode == "composite-cut";
  s.mode = s.cutPlane ? "composite" : mode;
  return s;
}

std::vector<std::string> defaultInputs() {
  const std::vector<SampleVolume> samples = sampleVolumes();
  std::vector<std::string> inputs{kScientific};
  if (const SampleVolume* ct = installed(samples, "cranium-ct")) inputs.push_back(ct->source);
  if (const SampleVolume* mri = installed(samples, "ch2")) inputs.push_back(mri->source);
  // Without the head CT the study still has a data set that is not generated (the viewer's
  // fallback, defaultSample, is Marschner-Lobb again).
  return inputs;
}
} // namespace

std::string defaultMriPath() {
  const std::vector<SampleVolume> samples = sampleVolumes();
  const SampleVolume* s = findSample(samples, "ch2");
  return s ? s->source : std::string();
}

std::string sampleModality(const std::string& source) {
  for (const SampleVolume& s : sampleVolumes())
    if (s.source == source) return s.modality;
  return {};
}

std::vector<AccuracyScene> defaultAccuracyScenes(bool quick) {
  const std::vector<SampleVolume> samples = sampleVolumes();
  const SampleVolume* ct = installed(samples, "cranium-ct");
  const SampleVolume* mri = installed(samples, "ch2");
  std::vector<AccuracyScene> scenes;
  auto add = [&](const std::string& input, const char* mode, bool light, bool quickSet, int rays, double stepScale) {
    AccuracyScene s = scene(input, mode);
    s.light = light;
    s.quick = quickSet;
    s.maxRefSupersample = rays;
    s.minRefStepScale = stepScale;
    scenes.push_back(s);
  };
  if (quick) { // references at 1/8 voxel: measured 62 s at 1/16 on the loaded VM
    add(kScientific, "composite", true, true, 0, 0.5);
    if (ct) add(ct->source, "composite-cut", true, true, 0, 0.5);
    if (mri) add(mri->source, "mip", true, true, 0, 0.5);
    return scenes;
  }
  // The scenes of the first study (2026-12-13) as they were; the new ones lighter, to stay under
  // 10 minutes on the 2-core VM: their references step 1/8 voxel (with 1/16 the run took 10 min
  // 54 s while the VM was loaded), and the cut plane (no ray ends early in its transparent near
  // half) and the MRI's composite (translucent) and iso take one ray per pixel. MIP
  // keeps 2x2 rays: with one ray at each pixel's centre a MIP reference is Catmull-Rom's own
  // frame at a fine step (measured: 0.10 dE for Catmull-Rom step 0.5 on the CT).
  for (const char* mode : {"composite", "iso", "mip", "levoy"}) add(kScientific, mode, false, false, 0, 0);
  if (ct) {
    add(ct->source, "composite", false, false, 0, 0);
    add(ct->source, "iso", false, false, 0, 0);
    add(ct->source, "mip", false, true, 0, 0.5);
    add(ct->source, "composite-cut", true, true, 1, 0.5);
  }
  if (mri) {
    add(mri->source, "composite", true, true, 1, 0.5);
    add(mri->source, "iso", true, true, 1, 0.5);
    add(mri->source, "mip", false, true, 0, 0.5);
  }
  return scenes;
}

std::vector<AccuracyScene> accuracyScenes(const std::vector<std::string>& inputs, const std::vector<std::string>& modes,
                                          bool quick) {
  if (inputs.empty() && modes.empty()) return defaultAccuracyScenes(quick);
  const std::vector<std::string> in = inputs.empty() ? defaultInputs() : inputs;
  const std::vector<std::string> md = modes.empty() ? std::vector<std::string>{"composite", "iso", "mip"} : modes;
  std::vector<AccuracyScene> scenes;
  for (const std::string& input : in)
    for (const std::string& mode : md) scenes.push_back(scene(input, mode));
  return scenes;
}

} // namespace voxlab
