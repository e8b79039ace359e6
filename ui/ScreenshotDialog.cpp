#include "ScreenshotDialog.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace voxlab {
namespace {
constexpr int kMaxScreenshotSide = 8192;
}

ScreenshotDialog::ScreenshotDialog(bool sideBySide, QSize windowSize, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Save Screenshot"));
  auto* layout = new QVBoxLayout(this);
  scope_ = new QButtonGroup(this);
  const char* names[] = {QT_TR_NOOP("Whole view"), QT_TR_NOOP("Left side"), QT_TR_NOOP("Right side")};
  for (int i = 0; i < 3; ++i) {
    auto* b = new QRadioButton(tr(names[i]), this);
    b->setEnabled(i == 0 || sideBySide);
    scope_->addButton(b, i);
    layout->addWidget(b);
  }
  scope_->button(0)->setChecked(true);
  windowSize_ = new QCheckBox(tr("At window size (%1 × %2)").arg(windowSize.width()).arg(windowSize.height()), this);
  windowSize_->setChecked(true);
  layout->addWidget(windowSize_);
  auto* form = new QFormLayout;
  width_ = new QSpinBox(this);
  height_ = new QSpinBox(this);
  for (QSpinBox* s : {width_, height_}) {
    s->setRange(16, kMaxScreenshotSide);
    s->setSuffix(tr(" px"));
    s->setEnabled(false);
  }
  width_->setValue(windowSize.width() * 2);
  height_->setValue(windowSize.height() * 2);
  form->addRow(tr("Width:"), width_);
  form->addRow(tr("Height:"), height_);
  layout->addLayout(form);
  connect(windowSize_, &QCheckBox::toggled, this, [this](bool on) {
    width_->setEnabled(!on);
    height_->setEnabled(!on);
  });
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

ScreenshotChoice ScreenshotDialog::choice() const {
  ScreenshotChoice c;
  c.scope = static_cast<ScreenshotScope>(scope_->checkedId());
  c.windowSize = windowSize_->isChecked();
  c.size = QSize(width_->value(), height_->value());
  return c;
}

} // namespace voxlab
