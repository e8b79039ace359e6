#pragma once
// `voxlab bench accuracy`: for each data set and mode, renders a converged reference and then
// our mapper over its accuracy knobs and VTK's mappers over their sample distances, all with
// the same camera, transfer function and image size, and measures each image's error against
// the reference and its median frame time. Writes a CSV and a JSON table and one PNG plot of
// error against time per data set and mode, with the Pareto front marked.
#include <string>
#include <vector>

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

// The command: returns the exit code. Needs a display (the caller re-executes under Xvfb) and
// a QGuiApplication for the plots (the caller makes one).
int runAccuracyBench(const std::vector<std::string>& args);
std::string accuracyUsage();

} // namespace voxlab
