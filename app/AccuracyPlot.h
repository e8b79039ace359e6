#pragma once
// Error against time as a PNG: one point per configuration (colour by mapper), frame time on a
// log axis, mean dE76 against the reference upwards, the Pareto front joined and labelled.
// Draws with QPainter on a QImage, so a QGuiApplication must exist (offscreen platform is fine).
#include <string>
#include <vector>

#include <QImage>

#include "AccuracyStudy.h"

namespace voxlab {

constexpr int kAccuracyPlotWidth = 1000, kAccuracyPlotHeight = 640;

// The plot as an image of kAccuracyPlotWidth x kAccuracyPlotHeight; a null image for no points.
QImage drawAccuracyPlot(const std::vector<AccuracyPoint>& points, const std::string& title);

// drawAccuracyPlot saved as PNG.
bool writeAccuracyPlot(const std::vector<AccuracyPoint>& points, const std::string& title,
                       const std::string& path, std::string& error);

} // namespace voxlab
