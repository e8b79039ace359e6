#include "ScreenshotDialog.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace voxlab {
namespace {
constexpr int kMaxScreenshotSide = 8192;
constexpr int kLargerFactor = 2; // the larger size offered first
constexpr int kTitleRoom = 160;  // beside the title: the window manager's icon and buttons

QString sizeText(QSize s) { return QObject::tr("%1 × %2").arg(s.width()).arg(s.height()); }
} // namespace

ScreenshotDialog::ScreenshotDialog(bool sideBySide, QSize viewSize, QWidget* parent)
    : QDialog(parent), sideBySide_(sideBySide), viewSize_(viewSize) {
  setWindowTitle(tr("Save Screenshot"));
  setObjectName("screenshotDialog");
  auto* layout = new QVBoxLayout(this);
  scope_ = new QButtonGroup(this);
  const char* names[] = {QT_TR_NOOP("Whole view"), QT_TR_NOOP("Left side"), QT_TR_NOOP("Right side")};
  const char* ids[] = {"shotWhole", "shotLeft", "shotRight"};
  for (int i = 0; i < 3; ++i) {
    const auto scope = static_cast<ScreenshotScope>(i);
    auto* b = new QRadioButton(tr("%1 (%2)").arg(tr(names[i]), sizeText(windowSizeOf(scope))), this);
    b->setObjectName(ids[i]);
    b->setEnabled(i == 0 || sideBySide);
    scope_->addButton(b, i);
    layout->addWidget(b);
  }
  scope_->button(0)->setChecked(true);
  windowSize_ = new QCheckBox(this);
  windowSize_->setObjectName("shotWindowSize");
  windowSize_->setChecked(true);
  layout->addWidget(windowSize_);
  auto* form = new QFormLayout;
  width_ = new QSpinBox(this);
  width_->setObjectName("shotWidth");
  height_ = new QSpinBox(this);
  height_->setObjectName("shotHeight");
  for (QSpinBox* s : {width_, height_}) {
    s->setRange(16, kMaxScreenshotSide);
    s->setSuffix(tr(" px"));
    s->setEnabled(false);
  }
  form->addRow(tr("Width:"), width_);
  form->addRow(tr("Height:"), height_);
  layout->addLayout(form);
  summary_ = new QLabel(this);
  summary_->setObjectName("shotSummary");
  layout->addWidget(summary_);
  connect(windowSize_, &QCheckBox::toggled, this, [this](bool on) {
    width_->setEnabled(!on);
    height_->setEnabled(!on);
    updateSummary();
  });
  connect(scope_, &QButtonGroup::idToggled, this, [this](int, bool on) {
    if (on) scopeChanged();
  });
  for (QSpinBox* s : {width_, height_}) connect(s, &QSpinBox::valueChanged, this, &ScreenshotDialog::updateSummary);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  scopeChanged();
  // Wide enough that a window manager's title bar shows the whole title.
  setMinimumWidth(std::max(sizeHint().width(), fontMetrics().horizontalAdvance(windowTitle()) + kTitleRoom));
}

QSize ScreenshotDialog::windowSizeOf(ScreenshotScope scope) const {
  // As ComparisonView::grab crops: the left side is the first half, the right side the rest.
  if (!sideBySide_ || scope == ScreenshotScope::WholeView) return viewSize_;
  const int half = viewSize_.width() / 2;
  return {scope == ScreenshotScope::LeftSide ? half : viewSize_.width() - half, viewSize_.height()};
}

void ScreenshotDialog::scopeChanged() {
  const QSize s = windowSizeOf(static_cast<ScreenshotScope>(scope_->checkedId()));
  windowSize_->setText(tr("At window size (%1)").arg(sizeText(s)));
  width_->setValue(std::min(s.width() * kLargerFactor, kMaxScreenshotSide));
  height_->setValue(std::min(s.height() * kLargerFactor, kMaxScreenshotSide));
  updateSummary();
}

void ScreenshotDialog::updateSummary() {
  const ScreenshotChoice c = choice();
  const QString what = scope_->checkedButton()->text().section(" (", 0, 0);
  summary_->setText(tr("Saves %1: %2 px").arg(what.toLower(), sizeText(c.windowSize ? windowSizeOf(c.scope) : c.size)));
}

ScreenshotChoice ScreenshotDialog::choice() const {
  ScreenshotChoice c;
  c.scope = static_cast<ScreenshotScope>(scope_->checkedId());
  c.windowSize = windowSize_->isChecked();
  c.size = QSize(width_->value(), height_->value());
  return c;
}

} // namespace voxlab
