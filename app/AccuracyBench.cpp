// `voxlab bench accuracy`: the scenes (AccuracyScenes.h), each studied by studyScene, then the
// report (AccuracyReport.h).
#include "AccuracyReport.h"
#include "AccuracyScenes.h"
#include "AccuracyStudy.h"
#include "Cli.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "vtk/RayCastMapper.h"

#include <QDir>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cstdio>
#include <memory>

namespace voxlab {

int runAccuracyBench(const std::vector<std::string>& args) {
  AccuracyArgs o;
  if (const std::string e = parseAccuracyArgs(args, o); !e.empty()) {
    std::fprintf(stderr, "voxlab bench accuracy: %s\n%s", e.c_str(), accuracyUsage().c_str());
    return 2;
  }
  const std::vector<AccuracyScene> scenes = accuracyScenes(o.inputs, o.modes, o.study.quick);
  std::string error;
  if (!QDir().mkpath(QString::fromStdString(o.out))) {
    std::fprintf(stderr, "voxlab bench accuracy: cannot create %s\n", o.out.c_str());
    return 1;
  }
  std::vector<AccuracyPoint> points;
  std::vector<AccuracyReference> references;
  vtkNew<vtkRenderWindow> window; // one for all renders (one X connection, one GL context)
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  std::unique_ptr<LoadResult> loaded; // the input of the last scene: consecutive scenes share it
  std::string loadedInput;
  for (const AccuracyScene& scene : scenes) {
    if (!loaded || loadedInput != scene.input) {
      LoadOptions options;
      options.modalityHint = scene.modalityHint;
      loaded = std::make_unique<LoadResult>(loadVolume(scene.input, options));
      loadedInput = scene.input;
      if (!loaded->ok) {
        std::fprintf(stderr, "voxlab bench accuracy: %s\n", loaded->error.c_str());
        return 1;
      }
    }
    const LoadedVolume& vol = loaded->volume;
    const std::string dataset = vol.displayName.empty() ? scene.input : vol.displayName;
    const TransferPreset& preset = defaultPresetFor(vol.info.modality, vol.info.range[0]);
    vtkNew<vtkVolumeProperty> property;
    applyPreset(preset, vol.info.range[0], vol.info.range[1], property);
    property->SetShade(o.shade ? 1 : 0);
    const bool ml = scene.input.rfind("generated:marschner-lobb", 0) == 0;
    int dims[3];
    vol.image->GetDimensions(dims);
    const float iso = ml ? 0.5f : autoIsoValue(property, vol.info.range[0], vol.info.range[1]);
    std::printf("%s, %s: %dx%dx%d, preset %s, iso %.4g, reference %s\n", dataset.c_str(), scene.label().c_str(), dims[0],
                dims[1], dims[2], preset.id.c_str(), iso, ml ? "exact analytic field" : "Catmull-Rom of the voxels");
    StudyOptions so = o.study;
    so.isoValue = iso;
    so.print = true;
    so.cutPlane = scene.cutPlane;
    so.quick = so.quick || scene.quick;
    so.light = scene.light;
    if (scene.maxRefSupersample > 0) so.refSupersample = std::min(so.refSupersample, scene.maxRefSupersample);
    so.refStepScale = std::max(so.refStepScale, scene.minRefStepScale);
    so.referencePng = o.out + "/" + accuracyFileStem(dataset, scene.label()) + "-reference.png";
    double referenceMs = 0.0;
    const std::vector<AccuracyPoint> got =
        studyScene(vol, property, nullptr, scene.mode, so, nullptr, window, error, &referenceMs);
    if (!error.empty()) {
      std::fprintf(stderr, "voxlab bench accuracy: %s\n", error.c_str());
      return 1;
    }
    references.push_back({dataset, scene.label(), referenceMs / 1000.0, ml, so.refSupersample, so.refStepScale,
                          so.light ? "light" : so.quick ? "quick" : "full"});
    points.insert(points.end(), got.begin(), got.end());
  }
  markParetoFront(points);
  if (!writeAccuracyReport(o.out, o.study, points, references, error)) {
    std::fprintf(stderr, "voxlab bench accuracy: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

} // namespace voxlab
