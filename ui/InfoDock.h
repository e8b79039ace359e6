#pragma once
// Dock with what is loaded: dimensions, spacing, origin, scalar type, range and a histogram.
#include <QDockWidget>

class QLabel;

namespace voxlab {

class Document;
class HistogramWidget;

class InfoDock : public QDockWidget {
  Q_OBJECT
public:
  explicit InfoDock(Document* document, QWidget* parent = nullptr);

private:
  void refresh();

  Document* document_;
  QLabel* text_;
  HistogramWidget* histogram_;
};

} // namespace voxlab
