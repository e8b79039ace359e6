#pragma once
// The convergence plot (issue 12 item 4): the error of the shown average against the reference
// after 1, 2, 4, ... accumulated frames, frames on a log2 axis and mean dE76 upwards, each
// frame count's seconds under its tick, so the curve shows what refining costs in time.
// Layout is computed without Qt (testable); drawing uses QPainter on a QImage, so a
// QGuiApplication must exist (the offscreen platform is fine).
#include <string>
#include <vector>

#include <QImage>

namespace voxlab {

struct ConvergeSample {
  int frames = 1;
  double seconds = 0.0;
  double meanDeltaE = 0.0;
};

constexpr int kConvergePlotWidth = 720, kConvergePlotHeight = 420;

struct ConvergePlotLayout {
  struct Point {
    double x = 0, y = 0; // pixels
  };
  std::vector<Point> points; // one per sample, in order
  double yLo = 0, yHi = 1;   // the error axis' range
  int left = 0, right = 0, top = 0, bottom = 0; // the plot area's edges (pixels)
};

// Where each sample goes: x by log2(frames) across the plot area, y linear in mean dE over a
// range padded to 10 % of the spread around the samples (never a zero-height axis).
ConvergePlotLayout layoutConvergePlot(const std::vector<ConvergeSample>& samples);

// The plot; a null image for no samples.
QImage drawConvergePlot(const std::vector<ConvergeSample>& samples, const std::string& title);

} // namespace voxlab
