#pragma once
// The configurations `voxlab bench accuracy` and the comparison dock's study time and compare
// for one mode: our mapper over its accuracy knobs (interpolation x step, then each other knob
// alone), VTK's mappers over their sample distances.
#include <string>
#include <vector>

#include "vtk/Technique.h"

namespace voxlab {

struct AccuracyVariant {
  std::string mapper, name, interpolation = "linear";
  double stepVoxels = 1.0; // sample distance in units of the smallest voxel spacing
  Technique technique;
  int coarsen = 1; // render at 1/coarsen of the size, shown enlarged (the interactive image factor)
};

// The variants of `mode` (composite, iso or mip; a cutting plane changes none of them); quick:
// fewer steps and filters.
// light: the smallest set, for the costly scenes of the default run (AccuracyScenes.h): ours at
// trilinear steps 2, 1 and 0.5, Catmull-Rom step 1 and the half-size image, VTK's fixed-point
// mapper at steps 2, 1 and 0.5 (not iso) and the GPU mapper at step 1.
std::vector<AccuracyVariant> accuracyVariants(const std::string& mode, bool quick, bool light = false);

} // namespace voxlab
