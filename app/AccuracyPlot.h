#pragma once
// Error against time as a PNG: one point per configuration (colour by mapper), frame time on a
// log axis, mean dE76 against the reference upwards, the Pareto front joined and numbered in
// time order (labels placed by PlotLabels.h so none overlaps another), and a key on the right:
// the mappers' colours, then each front number's configuration, time and error.
// Draws with QPainter on a QImage, so a QGuiApplication must exist (offscreen platform is fine).
#include <string>
#include <vector>

#include <QImage>

#include "AccuracyStudy.h"

namespace voxlab {

constexpr int kAccuracyPlotWidth = 1420, kAccuracyPlotHeight = 640;
constexpr int kAccuracyPlotKeyWidth = 400; // the key, inside kAccuracyPlotWidth

// The plot as an image of kAccuracyPlotWidth x kAccuracyPlotHeight; a null image for no points.
QImage drawAccuracyPlot(const std::vector<AccuracyPoint>& points, const std::string& title);

// drawAccuracyPlot saved as PNG.
bool writeAccuracyPlot(const std::vector<AccuracyPoint>& points, const std::string& title,
                       const std::string& path, std::string& error);

} // namespace voxlab
