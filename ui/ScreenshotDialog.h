#pragma once
// Asks what to save: the whole view or one side, at window size or a chosen larger size.
#include <QDialog>
#include <QSize>

#include "ComparisonView.h"

class QButtonGroup;
class QCheckBox;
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
  ScreenshotDialog(bool sideBySide, QSize windowSize, QWidget* parent = nullptr);
  ScreenshotChoice choice() const;

private:
  QButtonGroup* scope_;
  QCheckBox* windowSize_;
  QSpinBox* width_;
  QSpinBox* height_;
};

} // namespace voxlab
