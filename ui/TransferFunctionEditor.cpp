#include "TransferFunctionEditor.h"

#include "AxisTicks.h"

#include <QColorDialog>
#include <QKeyEvent>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace voxlab {
namespace {
constexpr double kHitRadius = 6.0;  // pixels
constexpr double kHandle = 4.0;     // point radius in pixels
constexpr double kBarHeight = 18.0; // colour bar
constexpr double kMargin = 6.0;
constexpr int kGradientStops = 64;

QColor toColor(const ColorPoint& c) { return QColor::fromRgbF(float(c.r), float(c.g), float(c.b)); }
} // namespace

TransferFunctionEditor::TransferFunctionEditor(QWidget* parent) : QWidget(parent), tf_(0.0, 1.0) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setToolTip(tr("Click: add a point · drag: move · right click or Delete: remove · "
                "double click a colour point: pick its colour"));
}

void TransferFunctionEditor::setFunction(const TransferFunction& tf) {
  tf_ = tf;
  const int n = kind_ == PointKind::Opacity ? static_cast<int>(tf_.opacity().size())
                                            : static_cast<int>(tf_.color().size());
  if (kind_ != PointKind::None && index_ >= n) select(PointKind::None, -1);
  update();
}

void TransferFunctionEditor::setHistogram(const core::Histogram& histogram) {
  histogram_ = histogram;
  update();
}

void TransferFunctionEditor::setLogCounts(bool log) {
  log_ = log;
  update();
}

void TransferFunctionEditor::select(PointKind kind, int index) {
  kind_ = index < 0 ? PointKind::None : kind;
  index_ = kind_ == PointKind::None ? -1 : index;
  update();
  emit selectionChanged();
}

QRectF TransferFunctionEditor::plotRect() const {
  // Below the bar: the tick marks and one line of value labels.
  const double axis = kTickLength + QFontMetricsF(font()).height();
  return QRectF(kMargin, kMargin, width() - 2 * kMargin, height() - 3 * kMargin - kBarHeight - axis);
}

QRectF TransferFunctionEditor::barRect() const {
  const QRectF p = plotRect();
  return QRectF(p.left(), p.bottom() + kMargin, p.width(), kBarHeight);
}

double TransferFunctionEditor::valueAt(double px) const {
  const QRectF p = plotRect();
  const double t = std::clamp((px - p.left()) / p.width(), 0.0, 1.0);
  return tf_.lo() + t * (tf_.hi() - tf_.lo());
}

double TransferFunctionEditor::opacityAtY(double py) const {
  const QRectF p = plotRect();
  return std::clamp((p.bottom() - py) / p.height(), 0.0, 1.0);
}

QPointF TransferFunctionEditor::opacityPointPos(double x, double a) const {
  const QRectF p = plotRect();
  return {p.left() + (x - tf_.lo()) / (tf_.hi() - tf_.lo()) * p.width(), p.bottom() - a * p.height()};
}

QPointF TransferFunctionEditor::colorPointPos(double x) const {
  const QRectF b = barRect();
  return {b.left() + (x - tf_.lo()) / (tf_.hi() - tf_.lo()) * b.width(), b.center().y()};
}

std::vector<Tick> TransferFunctionEditor::valueTicks() const {
  return horizontalTicks(QFontMetricsF(font()), tf_.lo(), tf_.hi(), barRect().width());
}

QRectF TransferFunctionEditor::valueLabelRect(const Tick& tick) const {
  const QRectF bar = barRect();
  return horizontalLabelRect(QFontMetricsF(font()), tick, bar.left(), bar.bottom());
}

int TransferFunctionEditor::hitOpacity(const QPointF& pos) const {
  for (int i = 0; i < static_cast<int>(tf_.opacity().size()); ++i) {
    const auto& o = tf_.opacity()[static_cast<std::size_t>(i)];
    if (QLineF(opacityPointPos(o.x, o.a), pos).length() <= kHitRadius) return i;
  }
  return -1;
}

int TransferFunctionEditor::hitColor(const QPointF& pos) const {
  if (!barRect().adjusted(-kHitRadius, -kHitRadius, kHitRadius, kHitRadius).contains(pos)) return -1;
  for (int i = 0; i < static_cast<int>(tf_.color().size()); ++i) {
    if (std::fabs(colorPointPos(tf_.color()[static_cast<std::size_t>(i)].x).x() - pos.x()) <= kHitRadius) return i;
  }
  return -1;
}

void TransferFunctionEditor::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QRectF plot = plotRect();
  p.setPen(palette().mid().color());
  p.drawRect(plot);
  // Histogram, scaled by its own peak.
  const auto& counts = histogram_.counts;
  if (!counts.empty() && histogram_.maxValue > histogram_.minValue) {
    auto height = [&](std::uint64_t c) { return log_ ? std::log1p(static_cast<double>(c)) : static_cast<double>(c); };
    const double peak = height(*std::max_element(counts.begin(), counts.end()));
    QPainterPath path(plot.bottomLeft());
    for (std::size_t i = 0; i < counts.size(); ++i) {
      const double v0 = histogram_.minValue + histogram_.binWidth() * static_cast<double>(i);
      const double x0 = opacityPointPos(v0, 0).x(), x1 = opacityPointPos(v0 + histogram_.binWidth(), 0).x();
      const double y = plot.bottom() - (peak > 0 ? height(counts[i]) / peak : 0.0) * plot.height();
      path.lineTo(std::clamp(x0, plot.left(), plot.right()), y);
      path.lineTo(std::clamp(x1, plot.left(), plot.right()), y);
    }
    path.lineTo(plot.bottomRight());
    path.closeSubpath();
    QColor fill = palette().mid().color();
    fill.setAlpha(120);
    p.fillPath(path, fill);
  }
  // Opacity curve over the histogram.
  QPolygonF curve;
  for (const auto& o : tf_.opacity()) curve << opacityPointPos(o.x, o.a);
  p.setPen(QPen(palette().text().color(), 1.5));
  p.drawPolyline(curve);
  for (int i = 0; i < static_cast<int>(tf_.opacity().size()); ++i) {
    const auto& o = tf_.opacity()[static_cast<std::size_t>(i)];
    const bool selected = kind_ == PointKind::Opacity && index_ == i;
    p.setBrush(selected ? palette().highlight() : palette().base());
    p.drawEllipse(opacityPointPos(o.x, o.a), kHandle + (selected ? 1 : 0), kHandle + (selected ? 1 : 0));
  }
  // Colour bar with its points.
  const QRectF bar = barRect();
  QLinearGradient gradient(bar.topLeft(), bar.topRight());
  for (int i = 0; i <= kGradientStops; ++i) {
    const double t = static_cast<double>(i) / kGradientStops;
    gradient.setColorAt(t, toColor(tf_.colorAt(tf_.lo() + t * (tf_.hi() - tf_.lo()))));
  }
  p.fillRect(bar, gradient);
  p.setPen(palette().mid().color());
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar);
  for (int i = 0; i < static_cast<int>(tf_.color().size()); ++i) {
    const auto& c = tf_.color()[static_cast<std::size_t>(i)];
    const QPointF at = colorPointPos(c.x);
    const bool selected = kind_ == PointKind::Color && index_ == i;
    QPolygonF marker;
    marker << QPointF(at.x(), bar.top()) << QPointF(at.x() - kHandle - 1, bar.bottom())
           << QPointF(at.x() + kHandle + 1, bar.bottom());
    p.setPen(QPen(selected ? palette().highlight().color() : palette().text().color(), selected ? 2.0 : 1.0));
    p.setBrush(toColor(c));
    p.drawPolygon(marker);
  }
  // The value axis: marks under the bar, faint lines across the plot, labels below.
  QColor grid = palette().mid().color();
  grid.setAlpha(90);
  for (const Tick& t : valueTicks()) {
    const double x = bar.left() + t.position;
    p.setPen(QPen(grid, 1.0));
    p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    p.setPen(palette().text().color());
    p.drawLine(QPointF(x, bar.bottom()), QPointF(x, bar.bottom() + kTickLength));
    p.drawText(valueLabelRect(t), Qt::AlignCenter, QString::fromStdString(t.label));
  }
  p.setPen(palette().text().color());
  p.drawText(plot.adjusted(4, 2, -4, -2), Qt::AlignTop | Qt::AlignRight, log_ ? tr("log count") : tr("count"));
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  int hit = hitOpacity(pos);
  PointKind kind = PointKind::Opacity;
  if (hit < 0) {
    hit = hitColor(pos);
    kind = PointKind::Color;
  }
  if (event->button() == Qt::RightButton) {
    if (hit >= 0) {
      select(kind, hit);
      removeSelected();
    }
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  if (hit < 0) { // a new point where the function already is, so adding it changes nothing yet
    const double x = valueAt(pos.x());
    if (barRect().adjusted(0, -kMargin, 0, kMargin).contains(pos)) {
      kind = PointKind::Color;
      ColorPoint c = tf_.colorAt(x);
      hit = tf_.insertColor(c);
    } else if (plotRect().contains(pos)) {
      kind = PointKind::Opacity;
      hit = tf_.insertOpacity({x, opacityAtY(pos.y())});
    } else {
      return;
    }
    emit edited(tf_, true);
  }
  select(kind, hit);
  dragging_ = true;
  update();
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_ || kind_ == PointKind::None) return;
  const QPointF pos = event->position();
  const double x = valueAt(pos.x());
  if (kind_ == PointKind::Opacity) {
    tf_.moveOpacity(index_, {x, opacityAtY(pos.y())});
  } else {
    ColorPoint c = tf_.color()[static_cast<std::size_t>(index_)];
    c.x = x;
    tf_.moveColor(index_, c);
  }
  update();
  emit edited(tf_, true);
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent*) {
  if (!dragging_) return;
  dragging_ = false;
  emit edited(tf_, false);
  emit dragFinished();
}

void TransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* event) {
  const int hit = hitColor(event->position());
  if (hit < 0) return;
  select(PointKind::Color, hit);
  ColorPoint c = tf_.color()[static_cast<std::size_t>(hit)];
  const QColor picked = QColorDialog::getColor(toColor(c), this, tr("Colour at %1").arg(c.x));
  if (!picked.isValid()) return;
  c.r = picked.redF();
  c.g = picked.greenF();
  c.b = picked.blueF();
  tf_.moveColor(hit, c);
  update();
  emit edited(tf_, false);
}

void TransferFunctionEditor::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
    removeSelected();
    return;
  }
  QWidget::keyPressEvent(event);
}

void TransferFunctionEditor::removeSelected() {
  const bool removed = kind_ == PointKind::Opacity ? tf_.removeOpacity(index_)
                       : kind_ == PointKind::Color ? tf_.removeColor(index_)
                                                   : false;
  if (!removed) return;
  select(PointKind::None, -1);
  emit edited(tf_, false);
}

} // namespace voxlab
