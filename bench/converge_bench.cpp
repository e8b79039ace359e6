// How a resting view converges (issue 12 item 4): our mapper in the window's mode (async
// frames, RayCastMapper::SetConverge), the error of the shown average against the reference
// render of the same camera after 1, 2, 4, ... frames, with the time spent and the last
// frame's change (the estimate the status bar shows). Prints a Markdown table; never asserts.
//   xvfb-run -a build/release/bin/voxlab_bench_converge [--input SRC] [--size WxH]
//       [--frames N] [--mode composite|mip|iso|levoy] [--shade 0|1] [--step S] [--plot FILE.png]
// Default: the default head CT, composite, shaded, 256x256, 64 frames, the equal default step.
#include "ConvergePlot.h"
#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/ImageMetrics.h"
#include "vtk/ComparisonScene.h"
#include "vtk/ImageCapture.h"
#include "vtk/RayCastMapper.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolumeProperty.h>

#include <QGuiApplication>
#include <QImage>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

using namespace voxlab;

namespace {
struct Scene {
  vtkNew<vtkRenderWindow> window;
  std::unique_ptr<ComparisonScene> scene;
  Scene(const LoadedVolume& vol, vtkVolumeProperty* property, const Technique& t, int w, int h, bool async) {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(w, h);
    window->SetDesiredUpdateRate(0.0001); // still
    scene = std::make_unique<ComparisonScene>(window);
    scene->setMapper(Side::Left, mapper_id::kVoxlab);
    scene->setLayout(ViewLayout::Single);
    scene->setShowLabels(false);
    scene->setTechnique(Side::Left, t);
    scene->setProperty(property);
    scene->setInput(vol.image);
    placeCamera(*scene, vol, CameraMove{30.0, 20.0, 1.0});
    if (async) scene->setAsyncFrames([] {});
  }
  RayCastMapper* ours() const { return RayCastMapper::SafeDownCast(scene->mapper(Side::Left)); }
  RgbImage shot() {
    window->Render();
    return captureWindow(window);
  }
};
} // namespace

int main(int argc, char** argv) {
  std::string input, modeName = "composite", plotPath;
  int width = 256, height = 256, frames = 64, shade = 1;
  double step = 0.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--input") input = argv[i + 1];
    else if (a == "--size") std::sscanf(argv[i + 1], "%dx%d", &width, &height);
    else if (a == "--frames") frames = std::atoi(argv[i + 1]);
    else if (a == "--mode") modeName = argv[i + 1];
    else if (a == "--shade") shade = std::atoi(argv[i + 1]);
    else if (a == "--step") step = std::atof(argv[i + 1]);
    else if (a == "--plot") plotPath = argv[i + 1];
  }
  core::RenderMode mode;
  if (!core::parseMode(modeName, mode) || frames < 1 || width < 8 || height < 8) {
    std::fprintf(stderr, "usage: voxlab_bench_converge [--input SRC] [--size WxH] [--frames N>=1] [--mode M] [--shade 0|1] [--step S] "
                 "[--plot FILE.png]\n");
    return 2;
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
  vtkNew<vtkVolumeProperty> property, refProperty;
  applyPreset(tf, vol.info.range[0], vol.info.range[1], property);
  property->SetShade(shade ? 1 : 0);
  refProperty->DeepCopy(property);
  Technique t;
  t.mode = mode;
  t.sampleDistance = step;

  // The reference of the same camera first (3x3 rays per pixel, step / 8), synchronously.
  Technique rt = t;
  rt.reference = true;
  rt.referenceSupersample = 3;
  Scene ref(vol, refProperty, rt, width, height, false);
  const RgbImage reference = ref.shot();

  Scene view(vol, property, t, width, height, true);
  view.ours()->SetConverge(true, frames, 0.0); // every frame up to the count
  std::printf("%s, preset %s, %s%s, %dx%d, step %.3g world units; error of the shown average against the reference "
              "(3x3 rays per pixel, step / 8)\n\n",
              input.c_str(), tf.id.c_str(), modeName.c_str(), shade ? " shaded" : "", width, height,
              effectiveSampleDistance(t, vol.image));
  std::printf("| frames | seconds | last change (RMS, 8-bit) | mean dE | max dE | PSNR dB |\n|---|---|---|---|---|---|\n");
  view.shot();
  std::vector<ConvergeSample> samples;
  int next = 1, printed = 0;
  for (int guard = 0; guard < 4 * frames + 8; ++guard) {
    if (!view.ours()->WaitForFullFrame(600.0)) break;
    const RgbImage shown = view.shot();
    const int n = view.ours()->GetConvergedFrames();
    if (n >= next || (n == frames && printed != n)) {
      printed = n;
      const core::ImageComparison c = core::compareImagesDetailed(shown.pixels.data(), reference.pixels.data(),
                                                                  shown.width, shown.height, 3, 3);
      std::printf("| %d | %.2f | %.3f | %.3f | %.2f | %.2f |\n", n, view.ours()->GetConvergeSeconds(),
                  n > 1 ? view.ours()->GetConvergeChange() : 0.0, c.meanDeltaE, c.maxDeltaE, c.psnr);
      std::fflush(stdout);
      samples.push_back({n, view.ours()->GetConvergeSeconds(), c.meanDeltaE});
      while (next <= n) next *= 2;
    }
    if (!view.ours()->IsConverging() && !view.ours()->IsFramePending()) break;
  }
  if (!plotPath.empty()) {
    // QPainter needs a GUI application; the offscreen platform draws without a display.
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication gui(argc, argv);
    const std::string title = vol.displayName + ", " + modeName + (shade ? " shaded" : "") + ": converging";
    const QImage plot = drawConvergePlot(samples, title);
    if (plot.isNull() || !plot.save(QString::fromStdString(plotPath))) {
      std::fprintf(stderr, "cannot write the plot %s\n", plotPath.c_str());
      return 1;
    }
    std::printf("\nwrote %s\n", plotPath.c_str());
  }
  return 0;
}
