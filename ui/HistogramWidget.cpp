#include "HistogramWidget.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace voxlab {

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(80);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void HistogramWidget::setHistogram(const core::Histogram& histogram) {
  histogram_ = histogram;
  update();
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  const auto& counts = histogram_.counts;
  if (counts.empty()) {
    p.drawText(rect(), Qt::AlignCenter, tr("no data"));
    return;
  }
  const int labelHeight = fontMetrics().height() + 2;
  const QRectF plot = QRectF(rect()).adjusted(2, 2, -2, -labelHeight);
  const double peak = std::log1p(static_cast<double>(*std::max_element(counts.begin(), counts.end())));
  QPainterPath path(plot.bottomLeft());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double h = peak > 0 ? std::log1p(static_cast<double>(counts[i])) / peak : 0.0;
    const double x0 = plot.left() + plot.width() * static_cast<double>(i) / counts.size();
    const double x1 = plot.left() + plot.width() * static_cast<double>(i + 1) / counts.size();
    const double y = plot.bottom() - h * plot.height();
    path.lineTo(x0, y);
    path.lineTo(x1, y);
  }
  path.lineTo(plot.bottomRight());
  path.closeSubpath();
  p.fillPath(path, palette().highlight());
  p.setPen(palette().text().color());
  const QRectF labels(plot.left(), plot.bottom() + 1, plot.width(), labelHeight);
  p.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, QString::number(histogram_.minValue, 'g', 5));
  p.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, QString::number(histogram_.maxValue, 'g', 5));
  p.drawText(labels, Qt::AlignHCenter | Qt::AlignVCenter, tr("log count"));
}

} // namespace voxlab
