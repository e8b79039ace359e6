#include "AccuracyPlot.h"

#include "vtk/MapperCatalog.h"

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace voxlab {
namespace {
// One colour per catalogue entry, in catalogue order (ours blue, VTK's GPU green, fixed-point
// orange, then the rest of matplotlib's tab10); grey for a mapper the catalogue lacks.
QColor colourOf(const std::string& mapper) {
  static const QColor palette[] = {{31, 119, 180}, {44, 160, 44}, {255, 127, 14}, {214, 39, 40}, {148, 103, 189},
                                   {140, 86, 75}, {227, 119, 194}, {188, 189, 34}, {23, 190, 207}};
  const auto& catalog = mapperCatalog();
  for (std::size_t i = 0; i < catalog.size(); ++i) {
    if (catalog[i].id == mapper) return palette[i % (sizeof palette / sizeof palette[0])];
  }
  return QColor(127, 127, 127);
}
} // namespace

QImage drawAccuracyPlot(const std::vector<AccuracyPoint>& points, const std::string& title) {
  if (points.empty()) return {};
  const int W = kAccuracyPlotWidth, H = kAccuracyPlotHeight, left = 80, right = 30, top = 50, bottom = 60;
  QImage img(W, H, QImage::Format_RGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  double tmin = 1e300, tmax = 0, emax = 0;
  for (const AccuracyPoint& a : points) {
    tmin = std::min(tmin, std::max(a.ms, 0.01));
    tmax = std::max(tmax, std::max(a.ms, 0.01));
    emax = std::max(emax, a.meanDeltaE);
  }
  const double lx0 = std::floor(std::log10(tmin)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(tmax)));
  emax = emax > 0 ? emax * 1.1 : 1.0;
  auto X = [&](double ms) {
    return left + (std::log10(std::max(ms, 0.01)) - lx0) / (lx1 - lx0) * (W - left - right);
  };
  auto Y = [&](double e) { return H - bottom - e / emax * (H - top - bottom); };
  // Axes, decades and grid.
  p.setPen(QPen(QColor(220, 220, 220), 1));
  QFont f = p.font();
  f.setPixelSize(12);
  p.setFont(f);
  for (double d = lx0; d <= lx1 + 1e-9; d += 1) {
    for (int m = 1; m < 10; ++m) {
      const double ms = std::pow(10.0, d) * m;
      if (std::log10(ms) > lx1 + 1e-9) break;
      p.setPen(QPen(QColor(m == 1 ? 200 : 235, m == 1 ? 200 : 235, m == 1 ? 200 : 235), 1));
      p.drawLine(QPointF(X(ms), top), QPointF(X(ms), H - bottom));
      if (m == 1 || m == 2 || m == 5) {
        p.setPen(Qt::black);
        p.drawText(QRectF(X(ms) - 40, H - bottom + 4, 80, 16), Qt::AlignHCenter, QString::number(ms) + " ms");
      }
    }
  }
  for (int i = 0; i <= 5; ++i) {
    const double e = emax * i / 5;
    p.setPen(QPen(QColor(220, 220, 220), 1));
    p.drawLine(QPointF(left, Y(e)), QPointF(W - right, Y(e)));
    p.setPen(Qt::black);
    p.drawText(QRectF(0, Y(e) - 8, left - 8, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(e, 'f', 2));
  }
  p.setPen(QPen(Qt::black, 1));
  p.drawRect(QRectF(left, top, W - left - right, H - top - bottom));
  p.drawText(QRectF(left, H - 28, W - left - right, 20), Qt::AlignHCenter, "median frame time (log scale)");
  p.save();
  p.translate(18, (top + H - bottom) / 2.0);
  p.rotate(-90);
  p.drawText(QRectF(-150, -12, 300, 20), Qt::AlignHCenter, "mean dE76 vs reference (lower is better)");
  p.restore();
  f.setPixelSize(15);
  f.setBold(true);
  p.setFont(f);
  p.drawText(QRectF(left, 12, W - left - right, 24), Qt::AlignHCenter, QString::fromStdString(title));
  f.setPixelSize(11);
  f.setBold(false);
  p.setFont(f);
  // Pareto front: joined in time order, labelled.
  std::vector<AccuracyPoint> front;
  for (const AccuracyPoint& a : points)
    if (a.pareto) front.push_back(a);
  std::sort(front.begin(), front.end(), [](const AccuracyPoint& a, const AccuracyPoint& b) { return a.ms < b.ms; });
  QPainterPath frontLine;
  for (std::size_t i = 0; i < front.size(); ++i) {
    const QPointF q(X(front[i].ms), Y(front[i].meanDeltaE));
    if (i == 0) frontLine.moveTo(q);
    else frontLine.lineTo(q);
  }
  p.setPen(QPen(QColor(60, 60, 60), 1.5, Qt::DashLine));
  p.drawPath(frontLine);
  for (const AccuracyPoint& a : points) {
    const QPointF q(X(a.ms), Y(a.meanDeltaE));
    p.setPen(QPen(a.pareto ? Qt::black : colourOf(a.mapper).darker(), a.pareto ? 1.5 : 1));
    p.setBrush(colourOf(a.mapper));
    p.drawEllipse(q, a.pareto ? 5.5 : 4.0, a.pareto ? 5.5 : 4.0);
    if (a.pareto) {
      p.setPen(Qt::black);
      p.drawText(q + QPointF(8, -6), QString::fromStdString(a.variant));
    }
  }
  // Legend.
  int ly = top + 10;
  std::vector<std::string> present; // the plotted mappers, in catalogue order
  for (const MapperEntry& e : mapperCatalog()) {
    if (std::any_of(points.begin(), points.end(), [&](const AccuracyPoint& a) { return a.mapper == e.id; })) {
      present.push_back(e.id);
    }
  }
  for (const std::string& m : present) {
    p.setPen(Qt::black);
    p.setBrush(colourOf(m));
    p.drawEllipse(QPointF(W - right - 110, ly + 6), 4.5, 4.5);
    p.drawText(QRectF(W - right - 100, ly - 2, 100, 16), Qt::AlignLeft, QString::fromStdString(m));
    ly += 18;
  }
  p.end();
  return img;
}

bool writeAccuracyPlot(const std::vector<AccuracyPoint>& points, const std::string& title,
                       const std::string& path, std::string& error) {
  if (points.empty()) {
    error = "nothing to plot for " + path;
    return false;
  }
  const QImage img = drawAccuracyPlot(points, title);
  if (!img.save(QString::fromStdString(path), "PNG")) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

} // namespace voxlab
