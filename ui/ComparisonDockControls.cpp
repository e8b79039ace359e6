// The comparison dock's controls: building the groups and keeping their values in QSettings.
#include "ComparisonDock.h"

#include "ComparisonImageWidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace voxlab {
namespace {
constexpr const char* kKey = "comparison/";
} // namespace

QWidget* ComparisonDock::buildCompareGroup(QWidget* parent) {
  QSettings s;
  auto* box = new QGroupBox(tr("Difference"), parent);
  auto* v = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  target_ = new QComboBox(box);
  target_->setObjectName("comparisonTarget");
  target_->addItem(tr("Left vs right"), 0);
  target_->addItem(tr("Left vs reference"), 1);
  target_->addItem(tr("Right vs reference"), 2);
  compare_ = new QPushButton(tr("Compare"), box);
  compare_->setObjectName("comparisonCompare");
  compare_->setToolTip(tr("Render both sides offscreen with the view's camera and compare them"));
  auto_ = new QCheckBox(tr("Auto"), box);
  auto_->setObjectName("comparisonAuto");
  auto_->setToolTip(tr("Compare again %1 ms after the view last changed").arg(kDebounceMs));
  auto_->setChecked(s.value(QString(kKey) + "auto", true).toBool());
  row->addWidget(target_, 1);
  row->addWidget(compare_);
  row->addWidget(auto_);
  v->addLayout(row);

  auto* shown = new QHBoxLayout;
  display_ = new QComboBox(box);
  display_->setObjectName("comparisonDisplay");
  display_->addItem(tr("Heat map"), 0);
  display_->addItem(tr("Swipe"), 1);
  display_->addItem(tr("Flicker"), 2);
  swipe_ = new QSlider(Qt::Horizontal, box);
  swipe_->setObjectName("comparisonSwipe");
  swipe_->setRange(0, 100);
  swipe_->setValue(50);
  swipe_->setToolTip(tr("Where the swipe divides the first image (left of it) from the second"));
  diffMode_ = new QComboBox(box);
  diffMode_->setObjectName("comparisonDiffMode");
  diffMode_->addItem(tr("|ΔRGB|"), static_cast<int>(core::DifferenceMode::Rgb));
  diffMode_->addItem(tr("ΔE76 (Lab)"), static_cast<int>(core::DifferenceMode::DeltaE76));
  heatMax_ = new QDoubleSpinBox(box);
  heatMax_->setObjectName("comparisonHeatMax");
  heatMax_->setRange(0.5, 442.0);
  heatMax_->setDecimals(1);
  heatMax_->setKeyboardTracking(false);
  heatMax_->setPrefix(tr("white at "));
  heatMax_->setToolTip(tr("Difference shown as white (black is 0, red a third, yellow two thirds)"));
  shown->addWidget(display_);
  shown->addWidget(swipe_, 1);
  v->addLayout(shown);
  auto* difference = new QHBoxLayout;
  difference->addWidget(diffMode_);
  difference->addWidget(heatMax_, 1);
  v->addLayout(difference);

  image_ = new ComparisonImageWidget(box);
  image_->setObjectName("comparisonImage");
  v->addWidget(image_, 1);
  metricsLabel_ = new QLabel(tr("—"), box);
  metricsLabel_->setObjectName("comparisonMetrics");
  metricsLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  metricsLabel_->setWordWrap(true);
  v->addWidget(metricsLabel_);
  status_ = new QLabel(box);
  status_->setObjectName("comparisonStatus");
  status_->setWordWrap(true);
  status_->setStyleSheet("color: #c08000");
  v->addWidget(status_);

  target_->setCurrentIndex(std::clamp(s.value(QString(kKey) + "target", 0).toInt(), 0, 2));
  diffMode_->setCurrentIndex(std::clamp(s.value(QString(kKey) + "diffMode", 0).toInt(), 0, 1));
  heatMax_->setValue(s.value(QString(kKey) + "heatMax", 32.0).toDouble());
  display_->setCurrentIndex(std::clamp(s.value(QString(kKey) + "display", 0).toInt(), 0, 2));
  image_->setDisplay(static_cast<ComparisonImageWidget::Display>(display_->currentIndex()));

  connect(compare_, &QPushButton::clicked, this, [this] { compare(); });
  connect(auto_, &QCheckBox::toggled, this, [this] { saveSettings(); });
  connect(target_, &QComboBox::currentIndexChanged, this, [this] {
    saveSettings();
    if (sides_.ok) updateDifference();
  });
  connect(diffMode_, &QComboBox::currentIndexChanged, this, [this] {
    // A useful default white point per unit: 32 of 442 |dRGB|, 10 dE (a clear difference).
    heatMax_->setValue(diffMode_->currentIndex() == 0 ? 32.0 : 10.0);
    saveSettings();
    if (sides_.ok) updateDifference();
  });
  connect(heatMax_, &QDoubleSpinBox::valueChanged, this, [this] {
    saveSettings();
    if (sides_.ok) updateDifference();
  });
  connect(display_, &QComboBox::currentIndexChanged, this, [this](int i) {
    image_->setDisplay(static_cast<ComparisonImageWidget::Display>(i));
    saveSettings();
  });
  connect(swipe_, &QSlider::valueChanged, this, [this](int value) {
    if (image_->display() != ComparisonImageWidget::Display::Swipe) display_->setCurrentIndex(1);
    image_->setSwipe(value / 100.0);
  });
  return box;
}

QWidget* ComparisonDock::buildTimingGroup(QWidget* parent) {
  auto* box = new QGroupBox(tr("Frame time"), parent);
  auto* v = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  frames_ = new QSpinBox(box);
  frames_->setObjectName("comparisonFrames");
  frames_->setRange(1, 100);
  frames_->setValue(QSettings().value(QString(kKey) + "frames", 5).toInt());
  frames_->setPrefix(tr("median of "));
  frames_->setSuffix(tr(" frames"));
  measure_ = new QPushButton(tr("Measure"), box);
  measure_->setObjectName("comparisonMeasure");
  measure_->setToolTip(tr("Render each side offscreen at the view's size and camera: one warm-up "
                          "frame (uploads, caches), then N timed frames; shows the median"));
  row->addWidget(frames_, 1);
  row->addWidget(measure_);
  v->addLayout(row);
  timing_ = new QLabel(tr("Offscreen, at one side's size, after a warm-up frame."), box);
  timing_->setObjectName("comparisonTiming");
  timing_->setWordWrap(true);
  v->addWidget(timing_);
  connect(frames_, &QSpinBox::valueChanged, this, [this] { saveSettings(); });
  connect(measure_, &QPushButton::clicked, this, [this] { measure(); });
  return box;
}

QWidget* ComparisonDock::buildReferenceGroup(QWidget* parent) {
  auto* box = new QGroupBox(tr("Reference"), parent);
  auto* v = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  referenceButton_ = new QPushButton(tr("Render Reference…"), box);
  referenceButton_->setObjectName("comparisonReference");
  referenceButton_->setToolTip(tr("Our ray caster, converged: double precision, 1/8 of the step, "
                                  "Catmull-Rom, supersampled pixels. Seconds to minutes."));
  supersample_ = new QSpinBox(box);
  supersample_->setObjectName("comparisonSupersample");
  supersample_->setRange(1, 4);
  supersample_->setValue(QSettings().value(QString(kKey) + "supersample", 2).toInt());
  supersample_->setPrefix(tr("rays per pixel "));
  supersample_->setSuffix(tr("²"));
  row->addWidget(referenceButton_, 1);
  row->addWidget(supersample_);
  v->addLayout(row);
  referenceStatus_ = new QLabel(tr("No reference yet."), box);
  referenceStatus_->setObjectName("comparisonReferenceStatus");
  referenceStatus_->setWordWrap(true);
  v->addWidget(referenceStatus_);
  connect(supersample_, &QSpinBox::valueChanged, this, [this] { saveSettings(); });
  connect(referenceButton_, &QPushButton::clicked, this, [this] { renderReferenceNow(); });
  return box;
}

void ComparisonDock::saveSettings() const {
  QSettings s;
  s.setValue(QString(kKey) + "auto", auto_->isChecked());
  s.setValue(QString(kKey) + "target", target_->currentIndex());
  s.setValue(QString(kKey) + "diffMode", diffMode_->currentIndex());
  s.setValue(QString(kKey) + "heatMax", heatMax_->value());
  s.setValue(QString(kKey) + "display", display_->currentIndex());
  s.setValue(QString(kKey) + "frames", frames_->value());
  s.setValue(QString(kKey) + "supersample", supersample_->value());
}

} // namespace voxlab
