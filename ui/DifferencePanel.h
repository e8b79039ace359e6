#pragma once
// The comparison dock's "Difference" panel: what is compared with what (left, right, the
// reference), Compare and Auto, the heat map / swipe / flicker image with its unit and white
// point, and the numbers of the last comparison. It keeps its choices in QSettings; the dock
// renders and compares, the panel only asks for it (signals) and shows the result.
#include <QGroupBox>

#include "SideComparison.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace voxlab {

class ComparisonImageWidget;

class DifferencePanel : public QGroupBox {
  Q_OBJECT
public:
  enum class Target { LeftVsRight = 0, LeftVsReference = 1, RightVsReference = 2 };

  // autoDelayMs: how long after the view last changed Auto compares (for the tooltip).
  DifferencePanel(int autoDelayMs, QWidget* parent = nullptr);

  Target target() const;
  void setTarget(Target target); // emits targetChanged when it changes
  bool autoCompare() const;
  core::DifferenceMode mode() const;
  float heatMax() const;
  ComparisonImageWidget* image() const { return image_; }

  // The comparison of a (named nameA) with b: the metrics, the two images and the heat map.
  void showDifference(const QString& nameA, const QString& nameB, const RgbImage& a, const RgbImage& b,
                      const DifferenceResult& result);
  void clearDifference(); // no images, no numbers
  void setStatus(const QString& text);

signals:
  void compareRequested();
  void targetChanged();
  void differenceChanged(); // the unit or the white point: the same images compared anew

private:
  void saveSettings() const;

  QComboBox* target_;
  QPushButton* compare_;
  QCheckBox* auto_;
  QComboBox* display_;
  QSlider* swipe_;
  QComboBox* diffMode_;
  QDoubleSpinBox* heatMax_;
  ComparisonImageWidget* image_;
  QLabel* metrics_;
  QLabel* status_;
};

} // namespace voxlab
