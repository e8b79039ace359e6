// Frame time of VoxLab's ray caster and of vtkFixedPointVolumeRayCastMapper per mode on the
// same scene (default head CT unless --input), in one run, with the PSNR between the two images
// where both render the same thing. Prints a Markdown table; never asserts.
//   xvfb-run -a build/release/bin/voxlab_bench_modes [--input SRC] [--size WxH] [--frames N]
//       [--step S] [--out DIR] [--modes mip,composite,...]
// Both mappers step at the same distance: --step S world units, else the equal default of
// effectiveSampleDistance (half the smallest voxel spacing) that every side of VoxLab uses.
// "cpu ms" is the process CPU time per timed frame (both mappers use every core): on a shared
// machine it moves less than wall time when other work competes for the cores.
#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/ImageMetrics.h"

#include <vtkNew.h>
#include <vtkVolumeProperty.h>

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace voxlab;

namespace {
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
} // namespace

int main(int argc, char** argv) {
  std::string input, outDir, modes;
  int width = 512, height = 512, frames = 5;
  double step = 0.0; // 0: the equal default step (vtk/Technique.h effectiveSampleDistance)
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--input") input = argv[i + 1];
    else if (a == "--size") std::sscanf(argv[i + 1], "%dx%d", &width, &height);
    else if (a == "--frames") frames = std::atoi(argv[i + 1]);
    else if (a == "--step") step = std::atof(argv[i + 1]);
    else if (a == "--out") outDir = argv[i + 1];
    else if (a == "--modes") modes = "," + std::string(argv[i + 1]) + ",";
  }
  std::string why;
  if (input.empty()) input = defaultSample(why).source;
  const LoadResult loaded = loadVolume(input);
  if (!loaded.ok) {
    std::fprintf(stderr, "%s\n", loaded.error.c_str());
    return 1;
  }
  const LoadedVolume& vol = loaded.volume;
  const TransferPreset& tf = defaultPresetFor(vol.info.modality, vol.info.range[0]);
  Technique stepOnly;
  stepOnly.sampleDistance = step;
  std::printf("%s, preset %s, %dx%d, step %.3g world units for both mappers, median of %d frames after a first\n\n",
              input.c_str(), tf.id.c_str(), width, height, effectiveSampleDistance(stepOnly, vol.image), frames);
  std::printf("| mode | shading | voxlab ms | fixedpoint ms | fixedpoint / voxlab | voxlab cpu ms | fixedpoint cpu ms | cpu ratio | PSNR dB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  struct Case { core::RenderMode mode; bool shade; bool vtkEquivalent; };
  const Case cases[] = {{core::RenderMode::Mip, false, true},      {core::RenderMode::MinIp, false, true},
                        {core::RenderMode::Composite, false, true}, {core::RenderMode::Composite, true, true},
                        {core::RenderMode::Isosurface, true, false}, {core::RenderMode::Levoy, true, false},
                        {core::RenderMode::Slicer, false, false}};
  for (const Case& c : cases) {
    if (!modes.empty() && modes.find("," + std::string(core::modeName(c.mode)) + ",") == std::string::npos) continue;
    vtkNew<vtkVolumeProperty> property;
    applyPreset(tf, vol.info.range[0], vol.info.range[1], property);
    property->SetShade(c.shade ? 1 : 0);
    OffscreenResult r[2];
    double cpuMs[2] = {0, 0};
    const char* mappers[2] = {mapper_id::kVoxlab, mapper_id::kFixedPoint};
    for (int m = 0; m < (c.vtkEquivalent ? 2 : 1); ++m) {
      OffscreenRequest req;
      req.leftMapper = mappers[m];
      req.width = width;
      req.height = height;
      req.timedFrames = frames;
      req.labels = false;
      req.technique[0].mode = c.mode;
      req.technique[0].sampleDistance = step;
      req.technique[0].interactiveAdjust = false;
      // CPU per frame: the whole run less a run without timed frames (window, first frame).
      req.timedFrames = 0;
      double c0 = cpuSeconds();
      renderOffscreen(vol, property, req);
      const double setup = cpuSeconds() - c0;
      req.timedFrames = frames;
      c0 = cpuSeconds();
      r[m] = renderOffscreen(vol, property, req);
      cpuMs[m] = 1000.0 * (cpuSeconds() - c0 - setup) / std::max(1, frames);
      if (!outDir.empty() && r[m].ok) {
        std::string error;
        writePng(r[m].image, outDir + "/" + core::modeName(c.mode) + (c.shade ? "_shaded_" : "_") + mappers[m] + ".png", error);
      }
    }
    if (!r[0].ok) {
      std::printf("| %s | FAILED: %s |\n", core::modeName(c.mode), r[0].error.c_str());
      continue;
    }
    if (c.vtkEquivalent && r[1].ok) {
      const auto d = compare(r[0].image, r[1].image);
      std::printf("| %s | %s | %.1f | %.1f | %.2f | %.1f | %.1f | %.2f | %.1f |\n", core::modeName(c.mode),
                  c.shade ? "on" : "off", r[0].medianFrameMs[0], r[1].medianFrameMs[0],
                  r[1].medianFrameMs[0] / r[0].medianFrameMs[0], cpuMs[0], cpuMs[1], cpuMs[1] / cpuMs[0], d.psnr);
    } else {
      std::printf("| %s | %s | %.1f | (no VTK equivalent) | | %.1f | | | |\n", core::modeName(c.mode),
                  c.shade ? "on" : "off", r[0].medianFrameMs[0], cpuMs[0]);
    }
    std::fflush(stdout);
  }
  return 0;
}
