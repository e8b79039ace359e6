#pragma once
// The comparison dock's "Frame time" panel: how many frames Measure times after a warm-up
// (kept in QSettings), the Measure button, and the last measurement as text.
#include <QGroupBox>

class QLabel;
class QPushButton;
class QSpinBox;

namespace voxlab {

class FrameTimePanel : public QGroupBox {
  Q_OBJECT
public:
  explicit FrameTimePanel(QWidget* parent = nullptr);

  int frames() const; // timed frames after the warm-up, 1..100
  void setTiming(const QString& text);

signals:
  void measureRequested();

private:
  QSpinBox* frames_;
  QPushButton* measure_;
  QLabel* timing_;
};

} // namespace voxlab
