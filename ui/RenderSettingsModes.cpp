// The render-settings dock's mode parameters (issue 11, item 7): what the side's mode reads
// besides the common settings, shown only for the mode that uses it. The iso value and colour
// are edited here (they used to sit in the cutting-plane dock); the Levoy triangle is edited in
// its own dock over the histogram, which this one opens on the chosen triangle.
#include "RenderSettingsDock.h"

#include "Document.h"
#include "DockControls.h"
#include "SessionEdit.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSignalBlocker>

#include <cmath>
#include <limits>
#include <tuple>

namespace voxlab {
namespace {
const Rgb kDefaultIsoColor{1.0f, 0.9f, 0.8f}; // where "auto" is unticked: bone-white

bool usesMode(const SideSettings& s, const CutPlaneSettings& plane, core::RenderMode m, bool front) {
  return front ? s.mode == m : plane.enabled && s.backMode == m;
}
} // namespace

void RenderSettingsDock::buildModeParameters(QWidget* body, QFormLayout* form) {
  isoGroup_ = new QGroupBox(tr("Iso-surface"), body);
  isoGroup_->setObjectName("settingsIsoGroup");
  auto* isoForm = new QFormLayout(isoGroup_);
  isoPlaneSide_ = makePlaneSideCombo(isoGroup_, "settingsIsoPlaneSide");
  isoPlaneSide_->setToolTip(tr("Which side of the cutting plane (with the plane off: the whole volume)"));
  isoForm->addRow(isoPlaneSide_);
  auto* isoRow = new QHBoxLayout;
  autoIso_ = new QCheckBox(tr("auto"), isoGroup_);
  autoIso_->setObjectName("settingsIsoAuto");
  autoIso_->setToolTip(tr("Where the opacity first reaches half its peak"));
  iso_ = new QDoubleSpinBox(isoGroup_);
  iso_->setObjectName("settingsIso");
  iso_->setDecimals(3);
  iso_->setKeyboardTracking(false);
  isoRow->addWidget(autoIso_);
  isoRow->addWidget(iso_, 1);
  isoForm->addRow(tr("Iso value"), isoRow);
  auto* colorRow = new QHBoxLayout;
  autoIsoColor_ = new QCheckBox(tr("auto"), isoGroup_);
  autoIsoColor_->setObjectName("settingsIsoColorAuto");
  autoIsoColor_->setToolTip(tr("The transfer function's colour at the iso value"));
  isoColor_ = new QPushButton(tr("Colour…"), isoGroup_);
  isoColor_->setObjectName("settingsIsoColor");
  colorRow->addWidget(isoColor_);
  colorRow->addWidget(autoIsoColor_);
  isoForm->addRow(tr("Iso colour"), colorRow);
  form->addRow(isoGroup_);

  levoyGroup_ = new QGroupBox(tr("Levoy triangle"), body);
  levoyGroup_->setObjectName("settingsLevoyGroup");
  auto* levoyRow = new QHBoxLayout(levoyGroup_);
  levoyPlaneSide_ = makePlaneSideCombo(levoyGroup_, "settingsLevoyPlaneSide");
  levoyEdit_ = new QPushButton(tr("Edit the triangle…"), levoyGroup_);
  levoyEdit_->setObjectName("settingsLevoyEdit");
  levoyEdit_->setToolTip(tr("Opens the Levoy dock on this side's triangle, over the value x gradient histogram"));
  levoyRow->addWidget(levoyPlaneSide_);
  levoyRow->addWidget(levoyEdit_);
  form->addRow(levoyGroup_);

  connect(isoPlaneSide_, &QComboBox::currentIndexChanged, this, &RenderSettingsDock::refreshModeParameters);
  connect(autoIso_, &QCheckBox::toggled, this, [this](bool on) {
    const float v = static_cast<float>(iso_->value());
    editLook([&](SideLook& l) { l.isoValue = on ? std::numeric_limits<float>::quiet_NaN() : v; }, tr("Iso value"));
  });
  connect(iso_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    editLook([&](SideLook& l) { l.isoValue = static_cast<float>(v); }, tr("Iso value"));
  });
  connect(autoIsoColor_, &QCheckBox::toggled, this, [this](bool on) {
    editLook([&](SideLook& l) {
      if (on) l.isoColor.reset();
      else if (!l.isoColor) l.isoColor = kDefaultIsoColor;
    }, tr("Iso colour"));
  });
  connect(isoColor_, &QPushButton::clicked, this, [this] {
    const SideSettings& s = document_->session().sides[static_cast<std::size_t>(side_->currentData().toInt())];
    const Rgb c = (isoPlaneSide_->currentData().toInt() == 0 ? s.front : s.back).isoColor.value_or(kDefaultIsoColor);
    const QColor picked = QColorDialog::getColor(QColor::fromRgbF(c[0], c[1], c[2]), this, tr("Iso colour"));
    if (!picked.isValid()) return;
    editLook([&](SideLook& l) { l.isoColor = Rgb{float(picked.redF()), float(picked.greenF()), float(picked.blueF())}; },
             tr("Iso colour"));
  });
  connect(levoyEdit_, &QPushButton::clicked, this, [this] {
    emit levoyTriangleRequested(side_->currentData().toInt(), levoyPlaneSide_->currentData().toInt());
  });
}

void RenderSettingsDock::editLook(const std::function<void(SideLook&)>& change, const QString& text) {
  const int shown = side_->currentData().toInt();
  const bool front = isoPlaneSide_->currentData().toInt() == 0;
  pushSessionEdit(undo_, document_, SessionPart::Looks, text, [&](Session& s) {
    for (int i = 0; i < 2; ++i) {
      if (i == shown || s.linked) change(front ? s.side(i).front : s.side(i).back);
    }
  });
}

void RenderSettingsDock::refreshModeParameters() {
  const Session& session = document_->session();
  const SideSettings& s = session.sides[static_cast<std::size_t>(side_->currentData().toInt())];
  const CutPlaneSettings& plane = session.plane;
  using core::RenderMode;
  // Each group shows only for a mode the side renders; the plane side picker only with the plane on.
  for (auto [group, combo, mode] : {std::tuple{isoGroup_, isoPlaneSide_, RenderMode::Isosurface},
                                    std::tuple{levoyGroup_, levoyPlaneSide_, RenderMode::Levoy}}) {
    const bool front = usesMode(s, plane, mode, true), back = usesMode(s, plane, mode, false);
    group->setVisible(front || back);
    const QSignalBlocker block(combo);
    if (!plane.enabled || !back) combo->setCurrentIndex(0);
    else if (!front) combo->setCurrentIndex(1);
    combo->setVisible(plane.enabled);
    combo->setEnabled(front && back);
  }
  const bool front = isoPlaneSide_->currentData().toInt() == 0;
  const SideLook& l = front ? s.front : s.back;
  const QSignalBlocker b0(autoIso_), b1(iso_), b2(autoIsoColor_);
  iso_->setRange(document_->valueMin(), document_->valueMax());
  autoIso_->setChecked(std::isnan(l.isoValue));
  iso_->setEnabled(!std::isnan(l.isoValue));
  if (!std::isnan(l.isoValue)) iso_->setValue(l.isoValue);
  autoIsoColor_->setChecked(!l.isoColor);
  isoColor_->setEnabled(l.isoColor.has_value());
  if (l.isoColor) {
    const Rgb& c = *l.isoColor;
    isoColor_->setStyleSheet(QString("background-color: %1").arg(QColor::fromRgbF(c[0], c[1], c[2]).name()));
  } else {
    isoColor_->setStyleSheet(QString());
  }
}

} // namespace voxlab
