#pragma once
// Asks what to save: the whole view or one side, at window size or a chosen larger size. The
// sizes follow the scope: a side is its own half of the view (the right side takes the odd
// pixel), and a larger size keeps that shape unless edited.
#include <QDialog>
#include <QSize>

#include "ComparisonView.h"

class QButtonGroup;
class QCheckBox;
class QLabel;
class QSpinBox;

namespace voxlab {

struct ScreenshotChoice {
  ScreenshotScope scope = ScreenshotScope::WholeView;
  bool windowSize = true;
  QSize size; // used when !windowSize: size of the saved image
};

class ScreenshotDialog : public QDialog {
  Q_OBJECT
public:
  // `viewSize`: the whole view in device pixels (both sides when `sideBySide`).
  ScreenshotDialog(bool sideBySide, QSize viewSize, QWidget* parent = nullptr);
  ScreenshotChoice choice() const;
  // What the scope saves at window size.
  QSize windowSizeOf(ScreenshotScope scope) const;

private:
  void scopeChanged();
  void updateSummary();

  bool sideBySide_;
  QSize viewSize_;
  QButtonGroup* scope_;
  QCheckBox* windowSize_;
  QSpinBox* width_;
  QSpinBox* height_;
  QLabel* summary_;
};

} // namespace voxlab
