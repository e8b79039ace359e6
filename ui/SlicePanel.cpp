#include "SlicePanel.h"

#include "SliceCursor.h"
#include "SliceView.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace voxlab {
namespace {
constexpr int kSpinSteps = 100; // one arrow click moves 1% of the data range
constexpr int kMaxDecimals = 6;

QDoubleSpinBox* numberBox(QWidget* parent, const char* name, const QString& tip) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setToolTip(tip);
  box->setKeyboardTracking(false); // typed numbers apply on Enter or focus out, not per digit
  box->setAccelerated(true);
  return box;
}
} // namespace

SlicePanel::SlicePanel(SliceCursor* cursor, QWidget* parent) : QWidget(parent), cursor_(cursor) {
  setObjectName("slicePanel");
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  width_ = numberBox(this, "sliceWindow", tr("Window width of the slice views (right drag: horizontal)"));
  level_ = numberBox(this, "sliceLevel", tr("Window level (centre) of the slice views (right drag: vertical)"));
  preset_ = new QComboBox(this);
  preset_->setObjectName("sliceWindowPreset");
  preset_->setToolTip(tr("Window of the slice views: the data's default, or a CT window"));
  preset_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  preset_->setPlaceholderText(tr("Custom"));
  bar->addWidget(new QLabel(tr("W"), this));
  bar->addWidget(width_, 1);
  bar->addWidget(new QLabel(tr("L"), this));
  bar->addWidget(level_, 1);
  bar->addWidget(preset_);

  splitter_ = new QSplitter(Qt::Vertical, this);
  splitter_->setObjectName("sliceSplitter");
  splitter_->setChildrenCollapsible(false);
  for (SliceOrientation o : kSliceOrientations) {
    auto* v = new SliceView(o, cursor_, splitter_);
    views_[static_cast<std::size_t>(o)] = v;
    splitter_->addWidget(v);
    connect(v, &SliceView::hovered, this, &SlicePanel::hovered);
  }

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(bar);
  layout->addWidget(splitter_, 1);

  connect(width_, &QDoubleSpinBox::valueChanged, this, [this](double w) {
    cursor_->setWindow({w, cursor_->window().level});
  });
  connect(level_, &QDoubleSpinBox::valueChanged, this, [this](double l) {
    cursor_->setWindow({cursor_->window().width, l});
  });
  connect(preset_, &QComboBox::activated, this, &SlicePanel::applyPreset);
  connect(cursor_, &SliceCursor::volumeChanged, this, &SlicePanel::onVolumeChanged);
  connect(cursor_, &SliceCursor::windowChanged, this, &SlicePanel::showWindow);
  onVolumeChanged();
}

SliceView* SlicePanel::view(SliceOrientation o) const { return views_[static_cast<std::size_t>(o)]; }

void SlicePanel::onVolumeChanged() {
  const VolumeInfo& info = cursor_->info();
  const double lo = info.range[0], hi = info.range[1];
  const double range = hi > lo ? hi - lo : 1.0;
  const int decimals = std::clamp(3 - static_cast<int>(std::floor(std::log10(range))), 0, kMaxDecimals);
  for (QDoubleSpinBox* box : {width_, level_}) {
    const QSignalBlocker block(box);
    box->setDecimals(decimals);
    box->setSingleStep(range / kSpinSteps);
  }
  {
    const QSignalBlocker block(width_);
    width_->setRange(kMinWidthShare * range, 2.0 * range); // clampWindow's bounds
  }
  {
    const QSignalBlocker block(level_);
    level_->setRange(lo - 0.5 * range, lo + 1.5 * range);
  }
  const QSignalBlocker block(preset_);
  preset_->clear();
  preset_->addItem(tr("Default"), QString());
  preset_->setItemData(0, tr("The data's window: the file's own, else for CT soft tissue, else the 1st to 99th "
                             "percentile of the values"),
                       Qt::ToolTipRole);
  if (cursor_->hounsfield()) {
    for (const NamedWindow& w : ctWindows()) {
      preset_->addItem(tr("%1 (%2/%3)").arg(QString::fromStdString(w.label)).arg(w.window.width).arg(w.window.level),
                       QString::fromStdString(w.id));
    }
  }
  preset_->setEnabled(cursor_->hasVolume());
  width_->setEnabled(cursor_->hasVolume());
  level_->setEnabled(cursor_->hasVolume());
  showWindow();
}

void SlicePanel::showWindow() {
  const WindowLevel& w = cursor_->window();
  const QSignalBlocker blockWidth(width_), blockLevel(level_), blockPreset(preset_);
  width_->setValue(w.width);
  level_->setValue(w.level);
  // The picker names the window when it is one of its entries, else shows "Custom".
  int match = w == cursor_->defaultWindowOfVolume() ? 0 : -1;
  for (int i = 1; i < preset_->count() && match < 0; ++i) {
    for (const NamedWindow& n : ctWindows()) {
      if (QString::fromStdString(n.id) == preset_->itemData(i).toString() && n.window == w) match = i;
    }
  }
  preset_->setCurrentIndex(match);
}

void SlicePanel::applyPreset(int index) {
  const QString id = preset_->itemData(index).toString();
  if (id.isEmpty()) {
    cursor_->setWindow(cursor_->defaultWindowOfVolume());
    return;
  }
  for (const NamedWindow& w : ctWindows()) {
    if (QString::fromStdString(w.id) == id) cursor_->setWindow(w.window);
  }
}

} // namespace voxlab
