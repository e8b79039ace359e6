#include "LevoyTriangleEditor.h"

#include "AxisTicks.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace voxlab {
namespace {
constexpr double kMargin = 6.0;
constexpr double kGrab = 8.0; // pixels around the apex and corners that start a drag
} // namespace

LevoyTriangleEditor::LevoyTriangleEditor(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setToolTip(tr("Drag the apex to move the base intensity, a top corner to change the radius; "
                "x: value, y: gradient magnitude (log counts)"));
}

void LevoyTriangleEditor::setHistogram(const GradientHistogram& h, double lo, double hi) {
  lo_ = lo;
  hi_ = hi > lo ? hi : lo + 1.0;
  image_ = QImage();
  gradientMax_ = h.empty() ? 0.0 : h.gradientMax;
  if (!h.empty()) {
    image_ = QImage(h.valueBins, h.gradientBins, QImage::Format_Grayscale8);
    const double peak = std::log1p(static_cast<double>(*std::max_element(h.counts.begin(), h.counts.end())));
    for (int g = 0; g < h.gradientBins; ++g) {
      uchar* row = image_.scanLine(h.gradientBins - 1 - g); // gradient 0 at the bottom
      for (int v = 0; v < h.valueBins; ++v) {
        const double t = peak > 0 ? std::log1p(static_cast<double>(h.at(v, g))) / peak : 0.0;
        row[v] = static_cast<uchar>(std::lround(255.0 * t));
      }
    }
  }
  update();
}

void LevoyTriangleEditor::setTriangle(double base, double radiusFraction, const Rgb& color, double opacity) {
  base_ = base;
  radius_ = radiusFraction;
  color_ = color;
  opacity_ = opacity;
  update();
}

double LevoyTriangleEditor::plotHeight() const {
  return std::max(1.0, height() - 2 * kMargin - kTickLength - QFontMetricsF(font()).height());
}

std::vector<Tick> LevoyTriangleEditor::gradientTicks() const {
  if (!(gradientMax_ > 0.0)) return {};
  return verticalTicks(QFontMetricsF(font()), 0.0, gradientMax_, plotHeight());
}

QRectF LevoyTriangleEditor::plotRect() const {
  // Left of the plot the gradient labels (as wide as the widest), below it the value labels.
  const QFontMetricsF fm(font());
  double labels = 0.0;
  for (const Tick& t : gradientTicks()) labels = std::max(labels, fm.horizontalAdvance(QString::fromStdString(t.label)));
  const double left = kMargin + (labels > 0 ? labels + kTickLength + 1 : 0.0);
  return QRectF(left, kMargin, std::max(1.0, width() - left - kMargin), plotHeight());
}

std::vector<Tick> LevoyTriangleEditor::valueTicks() const {
  return horizontalTicks(QFontMetricsF(font()), lo_, hi_, plotRect().width());
}

QRectF LevoyTriangleEditor::valueLabelRect(const Tick& tick) const {
  const QRectF plot = plotRect();
  return horizontalLabelRect(QFontMetricsF(font()), tick, plot.left(), plot.bottom());
}

QRectF LevoyTriangleEditor::gradientLabelRect(const Tick& tick) const {
  const QRectF plot = plotRect();
  return verticalLabelRect(QFontMetricsF(font()), tick, plot.left() - kTickLength - 1, plot.bottom());
}

double LevoyTriangleEditor::xOf(double value) const {
  const QRectF p = plotRect();
  return p.left() + (value - lo_) / (hi_ - lo_) * p.width();
}

double LevoyTriangleEditor::valueAt(double px) const {
  const QRectF p = plotRect();
  return lo_ + std::clamp((px - p.left()) / p.width(), 0.0, 1.0) * (hi_ - lo_);
}

QPointF LevoyTriangleEditor::apexPos() const { return {xOf(base_), plotRect().bottom()}; }

QPointF LevoyTriangleEditor::rightCornerPos() const {
  return {xOf(base_ + radius_ * (hi_ - lo_)), plotRect().top()};
}

void LevoyTriangleEditor::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), Qt::black);
  const QRectF plot = plotRect();
  if (!image_.isNull()) {
    p.drawImage(plot, image_);
  } else {
    p.setPen(Qt::gray);
    p.drawText(plot, Qt::AlignCenter, tr("no data"));
  }
  const QPointF apex = apexPos(), right = rightCornerPos();
  const QPointF left(2 * apex.x() - right.x(), right.y());
  QColor fill = QColor::fromRgbF(color_[0], color_[1], color_[2], static_cast<float>(0.15 + 0.5 * opacity_));
  p.setBrush(fill);
  p.setPen(QPen(Qt::white, 1.5));
  p.drawPolygon(QPolygonF({apex, right, left}));
  p.setBrush(Qt::white);
  for (const QPointF& handle : {apex, right, left}) p.drawEllipse(handle, 4, 4);
  // The axes: marks outside the plot, labels beyond them.
  p.setPen(Qt::lightGray);
  p.setBrush(Qt::NoBrush);
  for (const Tick& t : valueTicks()) {
    const double x = plot.left() + t.position;
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + kTickLength));
    p.drawText(valueLabelRect(t), Qt::AlignCenter, QString::fromStdString(t.label));
  }
  for (const Tick& t : gradientTicks()) {
    const double y = plot.bottom() - t.position;
    p.drawLine(QPointF(plot.left() - kTickLength, y), QPointF(plot.left(), y));
    p.drawText(gradientLabelRect(t), Qt::AlignRight | Qt::AlignVCenter, QString::fromStdString(t.label));
  }
  p.drawText(plot.adjusted(4, 2, -4, -2), Qt::AlignTop | Qt::AlignLeft, tr("|∇f|"));
  p.drawText(plot.adjusted(4, 2, -4, -2), Qt::AlignBottom | Qt::AlignRight, tr("value"));
}

void LevoyTriangleEditor::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const QPointF pos = event->position();
  const QPointF right = rightCornerPos();
  const QPointF left(2 * apexPos().x() - right.x(), right.y());
  if (QLineF(pos, right).length() <= kGrab || QLineF(pos, left).length() <= kGrab) {
    drag_ = Drag::Radius;
  } else {
    drag_ = Drag::Apex; // anywhere else moves the apex there
    base_ = valueAt(pos.x());
    update();
    emit edited(base_, radius_, true);
  }
}

void LevoyTriangleEditor::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) return;
  const double x = valueAt(event->position().x());
  if (drag_ == Drag::Apex) {
    base_ = x;
  } else {
    radius_ = std::clamp(std::fabs(x - base_) / (hi_ - lo_), 1e-3, 1.0);
  }
  update();
  emit edited(base_, radius_, true);
}

void LevoyTriangleEditor::mouseReleaseEvent(QMouseEvent*) {
  if (drag_ == Drag::None) return;
  drag_ = Drag::None;
  emit edited(base_, radius_, false);
  emit dragFinished();
}

} // namespace voxlab
