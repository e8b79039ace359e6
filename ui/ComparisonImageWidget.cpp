#include "ComparisonImageWidget.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cstring>

namespace voxlab {

QImage imageFromBottomUpRgb(const unsigned char* rgb, int width, int height) {
  QImage image(width, height, QImage::Format_RGB888);
  for (int y = 0; y < height; ++y) {
    std::memcpy(image.scanLine(height - 1 - y), rgb + static_cast<std::size_t>(y) * width * 3,
                static_cast<std::size_t>(width) * 3);
  }
  return image;
}

ComparisonImageWidget::ComparisonImageWidget(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 120);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  flicker_.setInterval(500);
  connect(&flicker_, &QTimer::timeout, this, [this] {
    showB_ = !showB_;
    update();
  });
}

void ComparisonImageWidget::setImages(const QImage& a, const QImage& b, const QImage& heat) {
  a_ = a;
  b_ = b;
  heat_ = heat;
  update();
}

void ComparisonImageWidget::setHeat(const QImage& heat) {
  heat_ = heat;
  update();
}

void ComparisonImageWidget::setLabels(const QString& a, const QString& b) {
  labelA_ = a;
  labelB_ = b;
  update();
}

void ComparisonImageWidget::setDisplay(Display display) {
  display_ = display;
  showB_ = false;
  if (display == Display::Flicker) {
    flicker_.start();
  } else {
    flicker_.stop();
  }
  setCursor(display == Display::Swipe ? Qt::SplitHCursor : Qt::CrossCursor);
  update();
}

void ComparisonImageWidget::setSwipe(double fraction) {
  swipe_ = std::clamp(fraction, 0.0, 1.0);
  update();
}

void ComparisonImageWidget::setFlickerInterval(int ms) { flicker_.setInterval(std::max(50, ms)); }

QSize ComparisonImageWidget::imageSize() const {
  if (!heat_.isNull()) return heat_.size();
  return a_.size();
}

QRect ComparisonImageWidget::target() const {
  const QSize s = imageSize();
  if (s.isEmpty()) return {};
  const QSize fit = s.scaled(size(), Qt::KeepAspectRatio);
  return QRect(QPoint((width() - fit.width()) / 2, (height() - fit.height()) / 2), fit);
}

QImage ComparisonImageWidget::shownImage() const {
  switch (display_) {
  case Display::Difference:
    return heat_;
  case Display::Flicker:
    return showB_ ? b_ : a_;
  case Display::Swipe: {
    if (a_.isNull() || b_.isNull() || a_.size() != b_.size()) return a_;
    QImage mixed = a_.convertToFormat(QImage::Format_RGB888);
    QPainter p(&mixed);
    const int split = static_cast<int>(swipe_ * a_.width() + 0.5);
    p.drawImage(QPoint(split, 0), b_, QRect(split, 0, b_.width() - split, b_.height()));
    return mixed;
  }
  }
  return {};
}

void ComparisonImageWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(20, 22, 26));
  const QRect t = target();
  if (t.isEmpty()) {
    p.setPen(Qt::lightGray);
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Press Compare to render both sides"));
    return;
  }
  p.setRenderHint(QPainter::SmoothPixmapTransform, false);
  p.drawImage(t, shownImage());
  p.setPen(Qt::white);
  const QRect text = t.adjusted(6, 4, -6, -4);
  if (display_ == Display::Swipe) {
    const int x = t.left() + static_cast<int>(swipe_ * t.width() + 0.5);
    p.setPen(QPen(QColor(255, 220, 0), 1));
    p.drawLine(x, t.top(), x, t.bottom());
    p.setPen(Qt::white);
    p.drawText(text, Qt::AlignLeft | Qt::AlignTop, labelA_);
    p.drawText(text, Qt::AlignRight | Qt::AlignTop, labelB_);
  } else if (display_ == Display::Flicker) {
    p.drawText(text, Qt::AlignLeft | Qt::AlignTop, showB_ ? labelB_ : labelA_);
  }
}

void ComparisonImageWidget::mousePressEvent(QMouseEvent* event) {
  const QRect t = target();
  if (t.isEmpty() || !t.contains(event->position().toPoint())) return;
  const QSize s = imageSize();
  if (display_ == Display::Swipe && event->button() == Qt::LeftButton &&
      !(event->modifiers() & Qt::ControlModifier)) {
    setSwipe((event->position().x() - t.left()) / t.width());
    return;
  }
  const int x = std::clamp(static_cast<int>((event->position().x() - t.left()) * s.width() / t.width()), 0, s.width() - 1);
  const int yTop = std::clamp(static_cast<int>((event->position().y() - t.top()) * s.height() / t.height()), 0, s.height() - 1);
  emit pixelClicked(x, s.height() - 1 - yTop);
}

} // namespace voxlab
