#pragma once
// Draws a value histogram with log-scaled counts (CT and MRI histograms are dominated by air).
#include <QWidget>

#include "core/Histogram.h"

namespace voxlab {

class HistogramWidget : public QWidget {
  Q_OBJECT
public:
  explicit HistogramWidget(QWidget* parent = nullptr);
  void setHistogram(const core::Histogram& histogram);
  QSize sizeHint() const override { return {260, 120}; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  core::Histogram histogram_;
};

} // namespace voxlab
