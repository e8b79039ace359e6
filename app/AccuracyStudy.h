#pragma once
// `voxlab bench accuracy`: for each data set and mode, renders a converged reference and then
// our mapper over its accuracy knobs and VTK's mappers over their sample distances, all with
// the same camera, transfer function and image size, and measures each image's error against
// the reference and its median frame time. Writes a CSV and a JSON table and one PNG plot of
// error against time per data set and mode, with the Pareto front marked.
// Split by concept: AccuracyVariants.h (what is timed), this file (the study of one scene and
// the command), AccuracyReport.h (the tables and plots), Cli.h (the arguments).
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "VolumeLoader.h"
#include "vtk/ImageCapture.h"

class vtkCamera;
class vtkRenderWindow;
class vtkVolumeProperty;

namespace voxlab {

struct AccuracyPoint {
  std::string dataset, mode, mapper, variant;
  std::string interpolation; // ours: nearest, linear, catmull-rom, bspline; VTK: linear
  double stepVoxels = 1.0;   // sample distance in units of the smallest voxel spacing
  double ms = 0.0;           // median frame time
  double psnr = 0.0, ssim = 0.0, meanDeltaE = 0.0, maxDeltaE = 0.0;
  bool pareto = false; // no other point of its data set and mode is both faster and better
};

// Marks the points no other point of the same data set and mode dominates (lower or equal
// time and mean dE, one strictly lower).
void markParetoFront(std::vector<AccuracyPoint>& points);

// How one scene is studied: the image size, the timing, the reference's quality and the
// variant set.
struct StudyOptions {
  int width = 256, height = 256;
  int frames = 3;                   // timed frames after the warm-up, for the median
  int refSupersample = 2;           // reference rays per pixel along each axis
  double refStepScale = 0.25;       // of the quarter-voxel frame step: 1/16 voxel
  bool quick = false;               // fewer variants
  bool light = false;               // fewest variants (accuracyVariants), before quick
  bool cutPlane = false;            // the cutting plane of AccuracyCutPlane.h on every render
  float isoValue = std::numeric_limits<float>::quiet_NaN(); // NaN: 0.5 for Marschner-Lobb, else auto
  bool print = false;               // the command's lines on stdout, the reference's percentages on stderr
  std::string referencePng;         // when set, the reference image is written there
};

// Called with the fraction of the study done and what comes next; false cancels. On the
// calling thread, between renders and during the reference (the caller may run its event loop).
using StudyProgress = std::function<bool(double fraction, const std::string& what)>;

// One data set and mode: the reference of the scene (our mapper's converged render; the exact
// analytic field for a generated Marschner-Lobb volume), then each variant of the mode timed and
// compared with it. The points' mode is `mode`, "composite-cut" with the cutting plane (composite
// only). MIP is studied unshaded. The property is copied (VTK's isosurface value is set on the copy); a null
// camera means the default view (placeCamera with no move); a null window means one of its own.
// Returns the points with the Pareto front marked; empty with `error` set when the reference
// fails or the study is cancelled (error "cancelled").
std::vector<AccuracyPoint> studyScene(const LoadedVolume& volume, vtkVolumeProperty* property, vtkCamera* camera,
                                      const std::string& mode, const StudyOptions& options,
                                      const StudyProgress& progress, vtkRenderWindow* window,
                                      std::string& error, double* referenceMs = nullptr);

// The command (AccuracyBench.cpp): parses its arguments (parseAccuracyArgs, Cli.h), studies
// every scene (AccuracyScenes.h) and writes the report (AccuracyReport.h); returns the exit code. Needs a display (the caller
// re-executes under Xvfb) and a QGuiApplication for the plots (the caller makes one).
int runAccuracyBench(const std::vector<std::string>& args);

} // namespace voxlab
