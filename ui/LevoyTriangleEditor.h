#pragma once
// Levoy's triangle over the value x gradient-magnitude histogram (log counts): the apex sits at
// (base intensity, gradient 0), the triangle is `radius` wide on either side at the largest
// gradient. Drag the apex to move the base, drag a top corner to change the radius.
#include <QImage>
#include <QWidget>

#include "GradientHistogram.h"
#include "NiceTicks.h"
#include "vtk/Technique.h"

namespace voxlab {

class LevoyTriangleEditor : public QWidget {
  Q_OBJECT
public:
  explicit LevoyTriangleEditor(QWidget* parent = nullptr);
  void setHistogram(const GradientHistogram& histogram, double lo, double hi);
  // base in data values, radius as a fraction of the range, colour and opacity for drawing.
  void setTriangle(double base, double radiusFraction, const Rgb& color, double opacity);
  double base() const { return base_; }
  double radiusFraction() const { return radius_; }

  QPointF apexPos() const;
  QPointF rightCornerPos() const;
  // The axes: values along the bottom, gradient magnitudes (0 .. the histogram's largest) up the
  // left, round numbers whose labels never overlap, and where each label is drawn.
  std::vector<Tick> valueTicks() const;
  std::vector<Tick> gradientTicks() const;
  QRectF valueLabelRect(const Tick& tick) const;
  QRectF gradientLabelRect(const Tick& tick) const;

  QSize sizeHint() const override { return {320, 200}; }
  QSize minimumSizeHint() const override { return {160, 100}; }

signals:
  void edited(double base, double radiusFraction, bool dragging);
  void dragFinished();

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

private:
  enum class Drag { None, Apex, Radius };
  QRectF plotRect() const;
  double plotHeight() const; // what the axes leave of the widget's height
  double valueAt(double px) const;
  double xOf(double value) const;

  QImage image_; // log counts, one pixel per bin
  double lo_ = 0.0, hi_ = 1.0;
  double gradientMax_ = 0.0; // 0: no histogram, no gradient axis
  double base_ = 0.5, radius_ = 0.05;
  Rgb color_{1, 1, 1};
  double opacity_ = 0.5;
  Drag drag_ = Drag::None;
};

} // namespace voxlab
