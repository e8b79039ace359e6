#include "DifferencePanel.h"

#include "ComparisonImageWidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace voxlab {
namespace {

constexpr const char* kKey = "comparison/";

QString number(double v, int decimals) {
  return std::isinf(v) ? QStringLiteral("∞") : QString::number(v, 'f', decimals);
}

} // namespace

DifferencePanel::DifferencePanel(int autoDelayMs, QWidget* parent) : QGroupBox(tr("Difference"), parent) {
  setObjectName("comparisonDifferencePanel");
  QSettings s;
  auto* v = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  target_ = new QComboBox(this);
  target_->setObjectName("comparisonTarget");
  target_->addItem(tr("Left vs right"), 0);
  target_->addItem(tr("Left vs reference"), 1);
  target_->addItem(tr("Right vs reference"), 2);
  compare_ = new QPushButton(tr("Compare"), this);
  compare_->setObjectName("comparisonCompare");
  compare_->setToolTip(tr("Render both sides offscreen with the view's camera and compare them"));
  auto_ = new QCheckBox(tr("Auto"), this);
  auto_->setObjectName("comparisonAuto");
  auto_->setToolTip(tr("Compare again %1 ms after the view last changed").arg(autoDelayMs));
  auto_->setChecked(s.value(QString(kKey) + "auto", true).toBool());
  row->addWidget(target_, 1);
  row->addWidget(compare_);
  row->addWidget(auto_);
  v->addLayout(row);

  auto* shown = new QHBoxLayout;
  display_ = new QComboBox(this);
  display_->setObjectName("comparisonDisplay");
  display_->addItem(tr("Heat map"), 0);
  display_->addItem(tr("Swipe"), 1);
  display_->addItem(tr("Flicker"), 2);
  swipe_ = new QSlider(Qt::Horizontal, this);
  swipe_->setObjectName("comparisonSwipe");
  swipe_->setRange(0, 100);
  swipe_->setValue(50);
  swipe_->setToolTip(tr("Where the swipe divides the first image (left of it) from the second"));
  diffMode_ = new QComboBox(this);
  diffMode_->setObjectName("comparisonDiffMode");
  diffMode_->addItem(tr("|ΔRGB|"), static_cast<int>(core::DifferenceMode::Rgb));
  diffMode_->addItem(tr("ΔE76 (Lab)"), static_cast<int>(core::DifferenceMode::DeltaE76));
  heatMax_ = new QDoubleSpinBox(this);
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

  image_ = new ComparisonImageWidget(this);
  image_->setObjectName("comparisonImage");
  v->addWidget(image_, 1);
  metrics_ = new QLabel(tr("—"), this);
  metrics_->setObjectName("comparisonMetrics");
  metrics_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  metrics_->setWordWrap(true);
  v->addWidget(metrics_);
  status_ = new QLabel(this);
  status_->setObjectName("comparisonStatus");
  status_->setWordWrap(true);
  status_->setStyleSheet("color: #c08000");
  v->addWidget(status_);

  target_->setCurrentIndex(std::clamp(s.value(QString(kKey) + "target", 0).toInt(), 0, 2));
  diffMode_->setCurrentIndex(std::clamp(s.value(QString(kKey) + "diffMode", 0).toInt(), 0, 1));
  heatMax_->setValue(s.value(QString(kKey) + "heatMax", 32.0).toDouble());
  display_->setCurrentIndex(std::clamp(s.value(QString(kKey) + "display", 0).toInt(), 0, 2));
  image_->setDisplay(static_cast<ComparisonImageWidget::Display>(display_->currentIndex()));

  connect(compare_, &QPushButton::clicked, this, &DifferencePanel::compareRequested);
  connect(auto_, &QCheckBox::toggled, this, [this] { saveSettings(); });
  connect(target_, &QComboBox::currentIndexChanged, this, [this] {
    saveSettings();
    emit targetChanged();
  });
  connect(diffMode_, &QComboBox::currentIndexChanged, this, [this] {
    // A useful default white point per unit: 32 of 442 |dRGB|, 10 dE (a clear difference).
    heatMax_->setValue(diffMode_->currentIndex() == 0 ? 32.0 : 10.0);
    saveSettings();
    emit differenceChanged();
  });
  connect(heatMax_, &QDoubleSpinBox::valueChanged, this, [this] {
    saveSettings();
    emit differenceChanged();
  });
  connect(display_, &QComboBox::currentIndexChanged, this, [this](int i) {
    image_->setDisplay(static_cast<ComparisonImageWidget::Display>(i));
    saveSettings();
  });
  connect(swipe_, &QSlider::valueChanged, this, [this](int value) {
    if (image_->display() != ComparisonImageWidget::Display::Swipe) display_->setCurrentIndex(1);
    image_->setSwipe(value / 100.0);
  });
}

DifferencePanel::Target DifferencePanel::target() const { return static_cast<Target>(target_->currentIndex()); }
void DifferencePanel::setTarget(Target target) { target_->setCurrentIndex(static_cast<int>(target)); }
bool DifferencePanel::autoCompare() const { return auto_->isChecked(); }
core::DifferenceMode DifferencePanel::mode() const {
  return static_cast<core::DifferenceMode>(diffMode_->currentData().toInt());
}
float DifferencePanel::heatMax() const { return static_cast<float>(heatMax_->value()); }

void DifferencePanel::showDifference(const QString& nameA, const QString& nameB, const RgbImage& a, const RgbImage& b,
                                     const DifferenceResult& result) {
  const core::ImageComparison& m = result.metrics;
  metrics_->setText(tr("<b>%1 vs %2</b><br>PSNR <b>%3 dB</b> · SSIM (Lab) <b>%4</b><br>"
                       "max |error| <b>%5</b> of 255 · mean ΔE <b>%6</b> · max ΔE %7<br>"
                       "largest pixel difference %8 (white at %9)")
                        .arg(nameA, nameB, number(m.psnr, 2), QString::number(m.ssim, 'f', 4))
                        .arg(m.maxAbsError).arg(number(m.meanDeltaE, 2), number(m.maxDeltaE, 1))
                        .arg(result.largest, 0, 'f', 1).arg(heatMax_->value(), 0, 'f', 1));
  image_->setLabels(nameA, nameB);
  image_->setImages(imageFromBottomUpRgb(a.pixels.data(), a.width, a.height),
                    imageFromBottomUpRgb(b.pixels.data(), b.width, b.height),
                    imageFromBottomUpRgb(result.heat.data(), result.width, result.height));
}

void DifferencePanel::clearDifference() {
  image_->setImages({}, {}, {});
  metrics_->setText(tr("—"));
}

void DifferencePanel::setStatus(const QString& text) { status_->setText(text); }

void DifferencePanel::saveSettings() const {
  QSettings s;
  s.setValue(QString(kKey) + "auto", auto_->isChecked());
  s.setValue(QString(kKey) + "target", target_->currentIndex());
  s.setValue(QString(kKey) + "diffMode", diffMode_->currentIndex());
  s.setValue(QString(kKey) + "heatMax", heatMax_->value());
  s.setValue(QString(kKey) + "display", display_->currentIndex());
}

} // namespace voxlab
