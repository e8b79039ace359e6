#pragma once
// What `voxlab bench accuracy` writes: the points as CSV, JSON and Markdown tables, one plot of
// error against time per data set and mode, and each front as text on stdout.
#include <string>
#include <vector>

#include "AccuracyStudy.h"

namespace voxlab {

// One reference render of the study: how long it took and whether it was the exact field.
struct AccuracyReference {
  std::string dataset, mode;
  double seconds = 0.0;
  bool exactField = false;
  int supersample = 2;       // rays per pixel along each axis
  double stepScale = 0.25;   // of a quarter voxel
  std::string variants = "full"; // the variant set: full, quick or light
};

// The points as the command's CSV table, header included.
std::string accuracyCsv(const std::vector<AccuracyPoint>& points);
bool writeAccuracyCsv(const std::vector<AccuracyPoint>& points, const std::string& path, std::string& error);

// "DATASET-MODE" with the data set's name made file-safe: the stem of its plot and reference.
std::string accuracyFileStem(const std::string& dataset, const std::string& mode);

// Writes accuracy.csv, accuracy.json, accuracy.md and DATASET-MODE.png into `outDir` (which
// exists), prints each data set and mode's Pareto front and a closing "wrote ..." line. The
// points' Pareto marks must be set. `study` gives the size, frames and reference quality the
// tables state. False with `error` set when a file cannot be written.
bool writeAccuracyReport(const std::string& outDir, const StudyOptions& study,
                         const std::vector<AccuracyPoint>& points,
                         const std::vector<AccuracyReference>& references, std::string& error);

} // namespace voxlab
