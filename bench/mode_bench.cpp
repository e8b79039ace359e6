// Frame time of VoxLab's ray caster and of vtkFixedPointVolumeRayCastMapper per mode on the
// same scene (default head CT unless --input), in one run, with the PSNR between the two images
// where both render the same thing. Prints a Markdown table; never asserts.
//   xvfb-run -a build/release/bin/voxlab_bench_modes [--input SRC] [--size WxH] [--frames N]
//       [--step S] [--out DIR]
#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/ImageMetrics.h"

#include <vtkNew.h>
#include <vtkVolumeProperty.h>

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace voxlab;

int main(int argc, char** argv) {
  std::string input, outDir;
  int width = 512, height = 512, frames = 5;
  double step = 1.0; // VTK's default sample distance, so both mappers take the same samples
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--input") input = argv[i + 1];
    else if (a == "--size") std::sscanf(argv[i + 1], "%dx%d", &width, &height);
    else if (a == "--frames") frames = std::atoi(argv[i + 1]);
    else if (a == "--step") step = std::atof(argv[i + 1]);
    else if (a == "--out") outDir = argv[i + 1];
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
  std::printf("%s, preset %s, %dx%d, step %.3g world units, median of %d frames after a first\n\n",
              input.c_str(), tf.id.c_str(), width, height, step, frames);
  std::printf("| mode | shading | voxlab ms | fixedpoint ms | fixedpoint / voxlab | PSNR dB |\n");
  std::printf("|---|---|---|---|---|---|\n");
  struct Case { core::RenderMode mode; bool shade; bool vtkEquivalent; };
  const Case cases[] = {{core::RenderMode::Mip, false, true},      {core::RenderMode::MinIp, false, true},
                        {core::RenderMode::Composite, false, true}, {core::RenderMode::Composite, true, true},
                        {core::RenderMode::Isosurface, true, false}, {core::RenderMode::Levoy, true, false},
                        {core::RenderMode::Slicer, false, false}};
  for (const Case& c : cases) {
    vtkNew<vtkVolumeProperty> property;
    applyPreset(tf, vol.info.range[0], vol.info.range[1], property);
    property->SetShade(c.shade ? 1 : 0);
    OffscreenResult r[2];
    const char* mappers[2] = {"voxlab", "fixedpoint"};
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
      r[m] = renderOffscreen(vol, property, req);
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
      std::printf("| %s | %s | %.1f | %.1f | %.2f | %.1f |\n", core::modeName(c.mode), c.shade ? "on" : "off",
                  r[0].medianFrameMs[0], r[1].medianFrameMs[0], r[1].medianFrameMs[0] / r[0].medianFrameMs[0], d.psnr);
    } else {
      std::printf("| %s | %s | %.1f | (no VTK equivalent) | | |\n", core::modeName(c.mode), c.shade ? "on" : "off",
                  r[0].medianFrameMs[0]);
    }
    std::fflush(stdout);
  }
  return 0;
}
