#pragma once
// The 1D transfer-function editor: the value histogram (log or linear counts) with the opacity
// curve and its points drawn over it, and a colour bar with the colour points below. Left click
// adds a point (on the curve or in the bar), dragging moves it, right click or Delete removes
// it, double click on a colour point picks its colour. It edits a copy of the function and
// says so through `edited`; the dock turns that into undoable document edits.
#include <QWidget>

#include "NiceTicks.h"
#include "TransferFunction.h"
#include "core/Histogram.h"

namespace voxlab {

enum class PointKind { None, Opacity, Color };

class TransferFunctionEditor : public QWidget {
  Q_OBJECT
public:
  explicit TransferFunctionEditor(QWidget* parent = nullptr);

  void setFunction(const TransferFunction& tf); // keeps the selection when it still exists
  const TransferFunction& function() const { return tf_; }
  void setHistogram(const core::Histogram& histogram);
  void setLogCounts(bool log);
  bool logCounts() const { return log_; }

  PointKind selectedKind() const { return kind_; }
  int selectedIndex() const { return index_; }
  void select(PointKind kind, int index);

  // Widget positions of a data value / opacity, for tests and the numeric entry.
  QPointF opacityPointPos(double x, double a) const;
  QPointF colorPointPos(double x) const;
  // The value axis under the colour bar: round values whose labels never overlap, and where
  // each label is drawn (widget coordinates).
  std::vector<Tick> valueTicks() const;
  QRectF valueLabelRect(const Tick& tick) const;

  QSize sizeHint() const override { return {320, 180}; }
  QSize minimumSizeHint() const override { return {160, 110}; }

signals:
  // The function after a mouse edit; `dragging` while a point follows the mouse.
  void edited(const voxlab::TransferFunction& tf, bool dragging);
  void dragFinished();
  void selectionChanged();

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  QRectF plotRect() const;
  QRectF barRect() const;
  double valueAt(double px) const;
  double opacityAtY(double py) const;
  // The point under the mouse, within a few pixels.
  int hitOpacity(const QPointF& pos) const;
  int hitColor(const QPointF& pos) const;
  void removeSelected();

  TransferFunction tf_;
  core::Histogram histogram_;
  bool log_ = true;
  PointKind kind_ = PointKind::None;
  int index_ = -1;
  bool dragging_ = false;
};

} // namespace voxlab
