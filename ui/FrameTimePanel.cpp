#include "FrameTimePanel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace voxlab {

namespace {
constexpr const char* kFramesKey = "comparison/frames";
} // namespace

FrameTimePanel::FrameTimePanel(QWidget* parent) : QGroupBox(tr("Frame time"), parent) {
  setObjectName("comparisonFrameTimePanel");
  auto* v = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  frames_ = new QSpinBox(this);
  frames_->setObjectName("comparisonFrames");
  frames_->setRange(1, 100);
  frames_->setValue(QSettings().value(kFramesKey, 5).toInt());
  frames_->setPrefix(tr("median of "));
  frames_->setSuffix(tr(" frames"));
  measure_ = new QPushButton(tr("Measure"), this);
  measure_->setObjectName("comparisonMeasure");
  measure_->setToolTip(tr("Render each side offscreen at the view's size and camera: one warm-up "
                          "frame (uploads, caches), then N timed frames; shows the median"));
  row->addWidget(frames_, 1);
  row->addWidget(measure_);
  v->addLayout(row);
  timing_ = new QLabel(tr("Offscreen, at one side's size, after a warm-up frame."), this);
  timing_->setObjectName("comparisonTiming");
  timing_->setWordWrap(true);
  v->addWidget(timing_);
  connect(frames_, &QSpinBox::valueChanged, this, [](int n) { QSettings().setValue(kFramesKey, n); });
  connect(measure_, &QPushButton::clicked, this, &FrameTimePanel::measureRequested);
}

int FrameTimePanel::frames() const { return frames_->value(); }
void FrameTimePanel::setTiming(const QString& text) { timing_->setText(text); }

} // namespace voxlab
