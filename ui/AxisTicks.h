#pragma once
// The editors' value axes: nice ticks (app/NiceTicks) measured with the widget's font, so that
// no two labels overlap, and drawn as short marks with their labels.
#include <QFontMetricsF>
#include <QPainter>
#include <QRectF>

#include "NiceTicks.h"

namespace voxlab {

// Space between neighbouring labels, in widths of an average character.
constexpr double kTickGapChars = 1.5;
constexpr double kTickLength = 3.0; // pixels

// Along a horizontal axis `length` px long: labels as wide as the font draws them.
inline std::vector<Tick> horizontalTicks(const QFontMetricsF& fm, double lo, double hi, double length) {
  return fitTicks(lo, hi, length, [&](const std::string& s) { return fm.horizontalAdvance(QString::fromStdString(s)); },
                  kTickGapChars * fm.averageCharWidth());
}

// Along a vertical axis: labels stack, each one line high.
inline std::vector<Tick> verticalTicks(const QFontMetricsF& fm, double lo, double hi, double length) {
  return fitTicks(lo, hi, length, [&](const std::string&) { return fm.height(); }, 0.5 * fm.height());
}

// The widget rectangle of a horizontal axis' label: its tick marks hang from `axisY` down,
// labels below them; x0 is where the axis begins.
inline QRectF horizontalLabelRect(const QFontMetricsF& fm, const Tick& t, double x0, double axisY) {
  return QRectF(x0 + t.labelStart, axisY + kTickLength, fm.horizontalAdvance(QString::fromStdString(t.label)), fm.height());
}

// A vertical axis counts up from `axisBottom`; labels end `right` px from the widget's left.
inline QRectF verticalLabelRect(const QFontMetricsF& fm, const Tick& t, double right, double axisBottom) {
  const double w = fm.horizontalAdvance(QString::fromStdString(t.label));
  return QRectF(right - w, axisBottom - t.labelStart - fm.height(), w, fm.height());
}

} // namespace voxlab
