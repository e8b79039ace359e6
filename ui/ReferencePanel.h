#pragma once
// The comparison dock's "Reference" panel: Render Reference, the rays per pixel along each axis
// (kept in QSettings) and what the current reference is.
#include <QGroupBox>

class QLabel;
class QPushButton;
class QSpinBox;

namespace voxlab {

class ReferencePanel : public QGroupBox {
  Q_OBJECT
public:
  explicit ReferencePanel(QWidget* parent = nullptr);

  int supersample() const; // rays per pixel along each axis, 1..4
  void setStatus(const QString& text);

signals:
  void renderRequested();

private:
  QPushButton* render_;
  QSpinBox* supersample_;
  QLabel* status_;
};

} // namespace voxlab
