#pragma once
// The comparison dock's ray probe: with "Probe" on, a click in the view (or Ctrl+click there at
// any time, and a click on the dock's image) plots what our mapper sampled along that pixel's
// ray on each side: value (scaled to its range on the ray), opacity, accumulated alpha, and
// the accumulated colour as a strip. VTK's mappers expose no samples: the side says so.
#include <QGroupBox>
#include <QPointer>
#include <QWidget>

#include <vector>

#include "RayProbe.h"

class QLabel;
class QPushButton;

namespace voxlab {

class ComparisonView;

// A QPainter plot of one ray's samples against t.
class ProbePlot : public QWidget {
  Q_OBJECT
public:
  explicit ProbePlot(QWidget* parent = nullptr);
  void setResult(const QString& title, const ProbeResult& result);
  const ProbeResult& result() const { return result_; }
  QSize sizeHint() const override { return {300, 130}; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  QString title_;
  ProbeResult result_;
};

class RayProbePanel : public QGroupBox {
  Q_OBJECT
public:
  RayProbePanel(ComparisonView* view, QWidget* parent = nullptr);
  ~RayProbePanel() override;

  // Probes both sides at pixel (x, y) of a side's renderer (origin bottom-left).
  void probe(int x, int y);
  void setProbing(bool on);
  bool probing() const;
  ProbePlot* plot(Side side) const { return plots_[static_cast<int>(side)]; }

signals:
  void probed(int x, int y);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  ComparisonView* view_;
  QPushButton* toggle_;
  QLabel* where_;
  ProbePlot* plots_[2];
  QPoint pressAt_;
  bool pressed_ = false;
};

} // namespace voxlab
