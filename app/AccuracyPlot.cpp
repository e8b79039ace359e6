#include "AccuracyPlot.h"

#include "PlotLabels.h"
#include "vtk/MapperCatalog.h"

#include <QColor>
#include <QFont>
#include <QFontMetricsF>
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
  // The key (mappers, then the front's numbers) takes the right-hand kAccuracyPlotKeyWidth.
  const int W = kAccuracyPlotWidth, H = kAccuracyPlotHeight, left = 80, right = 30 + kAccuracyPlotKeyWidth, top = 50,
            bottom = 60;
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
  // Pareto front: joined in time order, numbered 1, 2, ... in that order on the plot, the key
  // beside it says what each number is.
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
  constexpr double kFrontR = 5.5, kOtherR = 4.0;
  for (int pass = 0; pass < 2; ++pass) { // the front on top
    for (const AccuracyPoint& a : points) {
      if (a.pareto != (pass == 1)) continue;
      const QPointF q(X(a.ms), Y(a.meanDeltaE));
      p.setPen(QPen(a.pareto ? Qt::black : colourOf(a.mapper).darker(), a.pareto ? 1.5 : 1));
      p.setBrush(colourOf(a.mapper));
      const double r = a.pareto ? kFrontR : kOtherR;
      p.drawEllipse(q, r, r);
    }
  }
  f.setPixelSize(11);
  f.setBold(true);
  p.setFont(f);
  const QFontMetricsF fm(f);
  std::vector<LabelRequest> requests;
  std::vector<LabelBox> obstacles, avoid;
  for (std::size_t i = 0; i < front.size(); ++i) {
    const double x = X(front[i].ms), y = Y(front[i].meanDeltaE);
    const QString n = QString::number(i + 1);
    requests.push_back({x, y, std::ceil(fm.horizontalAdvance(n)) + 6, std::ceil(fm.height()) + 2});
    obstacles.push_back(markerBox(x, y, kFrontR + 1));
  }
  for (const AccuracyPoint& a : points)
    if (!a.pareto) avoid.push_back(markerBox(X(a.ms), Y(a.meanDeltaE), kOtherR));
  const LabelBox plotArea{static_cast<double>(left) + 1, static_cast<double>(top) + 1, W - left - right - 2.0,
                          H - top - bottom - 2.0};
  LabelLayoutOptions lo;
  lo.markerRadius = kFrontR + 1;
  const std::vector<LabelPlacement> placed = placeLabels(requests, plotArea, obstacles, avoid, lo);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const LabelBox& b = placed[i].box;
    const QRectF box(b.x, b.y, b.w, b.h);
    if (placed[i].leader) { // from the marker's edge to the box's nearest point
      const QPointF q(requests[i].x, requests[i].y);
      const QPointF near(std::clamp(q.x(), box.left(), box.right()), std::clamp(q.y(), box.top(), box.bottom()));
      const QPointF d = near - q;
      const double len = std::hypot(d.x(), d.y());
      p.setPen(QPen(QColor(90, 90, 90), 1));
      if (len > kFrontR) p.drawLine(q + d * (kFrontR / len), near);
    }
    p.setPen(QPen(QColor(90, 90, 90), 1));
    p.setBrush(QColor(255, 255, 255, 235));
    p.drawRect(box);
    p.setPen(Qt::black);
    p.drawText(box, Qt::AlignCenter, QString::number(i + 1));
  }
  // The key: the mappers' colours, then the front by number.
  const double kx = W - kAccuracyPlotKeyWidth - 10;
  double ky = top;
  f.setPixelSize(12);
  f.setBold(true);
  p.setFont(f);
  p.setPen(Qt::black);
  p.drawText(QRectF(kx, ky, kAccuracyPlotKeyWidth, 16), Qt::AlignLeft, "mappers");
  ky += 20;
  f.setBold(false);
  p.setFont(f);
  for (const MapperEntry& e : mapperCatalog()) {
    if (std::none_of(points.begin(), points.end(), [&](const AccuracyPoint& a) { return a.mapper == e.id; })) continue;
    p.setPen(Qt::black);
    p.setBrush(colourOf(e.id));
    p.drawEllipse(QPointF(kx + 8, ky + 8), 4.5, 4.5);
    p.drawText(QRectF(kx + 20, ky, kAccuracyPlotKeyWidth - 20, 16), Qt::AlignLeft | Qt::AlignVCenter,
               QString::fromStdString(e.id));
    ky += 18;
  }
  ky += 12;
  f.setBold(true);
  p.setFont(f);
  p.drawText(QRectF(kx, ky, kAccuracyPlotKeyWidth, 16), Qt::AlignLeft, "Pareto front, fastest first");
  ky += 18;
  f.setBold(false);
  f.setPixelSize(11);
  p.setFont(f);
  const QFontMetricsF km(f);
  const double numW = 24, msW = 64, deW = 44, nameW = kAccuracyPlotKeyWidth - numW - msW - deW - 8;
  p.drawText(QRectF(kx + numW, ky, nameW, 15), Qt::AlignLeft, "configuration");
  p.drawText(QRectF(kx + numW + nameW, ky, msW, 15), Qt::AlignRight, "ms");
  p.drawText(QRectF(kx + numW + nameW + msW, ky, deW, 15), Qt::AlignRight, "dE");
  ky += 16;
  const double rowH = std::clamp((H - 10 - ky) / std::max<std::size_t>(1, front.size()), 9.0, 16.0);
  if (rowH < 14) {
    f.setPixelSize(static_cast<int>(rowH) - 2);
    p.setFont(f);
  }
  for (std::size_t i = 0; i < front.size(); ++i) {
    if (ky + rowH > H - 4) { // not one more row fits: say how many are left out
      p.drawText(QRectF(kx, ky, kAccuracyPlotKeyWidth, rowH), Qt::AlignLeft,
                 QString("... %1 more in accuracy.md").arg(front.size() - i));
      break;
    }
    const AccuracyPoint& a = front[i];
    p.drawText(QRectF(kx, ky, numW - 4, rowH), Qt::AlignRight | Qt::AlignVCenter, QString::number(i + 1));
    p.drawText(QRectF(kx + numW, ky, nameW, rowH), Qt::AlignLeft | Qt::AlignVCenter,
               km.elidedText(QString::fromStdString(a.variant), Qt::ElideRight, nameW - 4));
    p.drawText(QRectF(kx + numW + nameW, ky, msW, rowH), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(a.ms, 'f', 1));
    p.drawText(QRectF(kx + numW + nameW + msW, ky, deW, rowH), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(a.meanDeltaE, 'f', 2));
    ky += rowH;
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
