#include "ConvergePlot.h"

#include "NiceTicks.h"

#include <QColor>
#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace voxlab {

ConvergePlotLayout layoutConvergePlot(const std::vector<ConvergeSample>& samples) {
  ConvergePlotLayout l;
  l.left = 70;
  l.right = kConvergePlotWidth - 30;
  l.top = 50;
  l.bottom = kConvergePlotHeight - 70;
  if (samples.empty()) return l;
  double lo = samples.front().meanDeltaE, hi = lo;
  int maxFrames = 1;
  for (const ConvergeSample& s : samples) {
    lo = std::min(lo, s.meanDeltaE);
    hi = std::max(hi, s.meanDeltaE);
    maxFrames = std::max(maxFrames, s.frames);
  }
  const double pad = std::max(0.1 * (hi - lo), 1e-3 * std::max(1.0, std::fabs(hi)));
  l.yLo = std::max(0.0, lo - pad);
  l.yHi = hi + pad;
  const double span = std::max(1.0, std::log2(static_cast<double>(maxFrames)));
  for (const ConvergeSample& s : samples) {
    const double u = std::log2(static_cast<double>(std::max(1, s.frames))) / span;
    const double v = (s.meanDeltaE - l.yLo) / (l.yHi - l.yLo);
    l.points.push_back({l.left + u * (l.right - l.left), l.bottom - v * (l.bottom - l.top)});
  }
  return l;
}

QImage drawConvergePlot(const std::vector<ConvergeSample>& samples, const std::string& title) {
  if (samples.empty()) return {};
  const ConvergePlotLayout l = layoutConvergePlot(samples);
  QImage img(kConvergePlotWidth, kConvergePlotHeight, QImage::Format_RGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  QFont f = p.font();
  f.setPixelSize(12);
  p.setFont(f);
  const QFontMetricsF fm(f);
  const QColor grid(225, 225, 225), axis(90, 90, 90), curve(31, 119, 180);
  // The error axis: nice ticks whose labels keep 6 px apart (the axis runs upwards).
  const auto ticks = fitTicks(l.yLo, l.yHi, l.bottom - l.top, [&](const std::string&) { return fm.height(); }, 6.0);
  for (const Tick& t : ticks) {
    const double y = l.bottom - t.position;
    p.setPen(QPen(grid, 1));
    p.drawLine(QPointF(l.left, y), QPointF(l.right, y));
    p.setPen(axis);
    const QString s = QString::fromStdString(t.label);
    p.drawText(QPointF(l.left - 8 - fm.horizontalAdvance(s), y + 0.35 * fm.height()), s);
  }
  // The frame axis: one tick per sample (powers of two), its seconds below.
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double x = l.points[i].x;
    p.setPen(QPen(grid, 1));
    p.drawLine(QPointF(x, l.top), QPointF(x, l.bottom));
    p.setPen(axis);
    const QString n = QString::number(samples[i].frames);
    p.drawText(QPointF(x - 0.5 * fm.horizontalAdvance(n), l.bottom + 16), n);
    char sec[32];
    std::snprintf(sec, sizeof sec, "%.2f s", samples[i].seconds);
    const QString s = QString::fromLatin1(sec);
    p.setPen(QColor(140, 140, 140));
    p.drawText(QPointF(x - 0.5 * fm.horizontalAdvance(s), l.bottom + 32), s);
  }
  p.setPen(QPen(axis, 1));
  p.drawRect(QRectF(l.left, l.top, l.right - l.left, l.bottom - l.top));
  p.drawText(QPointF(0.5 * (l.left + l.right) - 120, kConvergePlotHeight - 14),
             "frames accumulated (log2), seconds spent below");
  p.save();
  p.translate(18, 0.5 * (l.top + l.bottom) + 90);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), "mean dE76 against the reference");
  p.restore();
  // The curve and its points.
  QPainterPath path;
  for (std::size_t i = 0; i < l.points.size(); ++i) {
    const QPointF q(l.points[i].x, l.points[i].y);
    if (i == 0) path.moveTo(q);
    else path.lineTo(q);
  }
  p.setPen(QPen(curve, 2));
  p.drawPath(path);
  p.setBrush(curve);
  for (const auto& pt : l.points) p.drawEllipse(QPointF(pt.x, pt.y), 3.5, 3.5);
  QFont tf = f;
  tf.setPixelSize(15);
  tf.setBold(true);
  p.setFont(tf);
  p.setPen(Qt::black);
  p.drawText(QPointF(l.left, 30), QString::fromStdString(title));
  return img;
}

} // namespace voxlab
