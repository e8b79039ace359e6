#pragma once
// Shows the comparison dock's images, scaled to fit with their aspect ratio: the difference heat
// map, a swipe between the two compared images (A left of the divider, B right of it) or a
// flicker that alternates them on a timer. Display only: it computes no metric.
#include <QImage>
#include <QTimer>
#include <QWidget>

namespace voxlab {

class ComparisonImageWidget : public QWidget {
  Q_OBJECT
public:
  enum class Display { Difference = 0, Swipe = 1, Flicker = 2 };

  explicit ComparisonImageWidget(QWidget* parent = nullptr);

  void setImages(const QImage& a, const QImage& b, const QImage& heat);
  void setHeat(const QImage& heat);
  void setLabels(const QString& a, const QString& b);
  void setDisplay(Display display);
  Display display() const { return display_; }
  void setSwipe(double fraction); // 0..1, where the divider is
  double swipe() const { return swipe_; }
  void setFlickerInterval(int ms);
  // What is on screen now (for tests): the heat map, A or B in flicker, the mixed swipe.
  QImage shownImage() const;
  bool showingB() const { return showB_; }
  const QImage& heat() const { return heat_; }

  QSize sizeHint() const override { return {320, 240}; }

signals:
  // A click on the image, in its pixels with the origin bottom-left (VTK's convention).
  void pixelClicked(int x, int y);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

private:
  QRect target() const; // where the image lies in the widget
  QSize imageSize() const;

  QImage a_, b_, heat_;
  QString labelA_, labelB_;
  Display display_ = Display::Difference;
  double swipe_ = 0.5;
  bool showB_ = false;
  QTimer flicker_;
};

// RgbImage-style pixels (RGB, rows bottom to top) as a QImage (rows top to bottom).
QImage imageFromBottomUpRgb(const unsigned char* rgb, int width, int height);

} // namespace voxlab
