#include "LevoyDock.h"

#include "DockControls.h"
#include "vtk/MapperCatalog.h"
#include "Document.h"
#include "LevoyTriangleEditor.h"
#include "SessionEdit.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

namespace voxlab {

LevoyDock::LevoyDock(Document* document, QUndoStack* undo, QWidget* parent)
    : QDockWidget(parent), document_(document), undo_(undo) {
  setObjectName("LevoyDock");
  setDockTitles(this, tr("Levoy"), tr("Levoy 2D transfer function"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* top = new QHBoxLayout;
  side_ = makeViewSideCombo(body, "levoySide");
  planeSide_ = makePlaneSideCombo(body, "levoyPlaneSide");
  top->addWidget(side_);
  top->addWidget(planeSide_);
  layout->addLayout(top);
  editor_ = new LevoyTriangleEditor(body);
  editor_->setObjectName("levoyEditor");
  layout->addWidget(editor_, 1);

  auto* form = new QFormLayout;
  base_ = new QDoubleSpinBox(body);
  base_->setObjectName("levoyBase");
  base_->setDecimals(3);
  base_->setKeyboardTracking(false);
  radius_ = new QDoubleSpinBox(body);
  radius_->setObjectName("levoyRadius");
  radius_->setRange(0.001, 1.0);
  radius_->setSingleStep(0.01);
  radius_->setDecimals(3);
  radius_->setKeyboardTracking(false);
  radius_->setToolTip(tr("Half-width at the largest gradient, as a fraction of the value range"));
  opacity_ = new QDoubleSpinBox(body);
  opacity_->setObjectName("levoyOpacity");
  opacity_->setRange(0.0, 1.0);
  opacity_->setSingleStep(0.05);
  opacity_->setKeyboardTracking(false);
  auto* colorRow = new QHBoxLayout;
  color_ = new QPushButton(tr("Colour…"), body);
  color_->setObjectName("levoyColor");
  autoColor_ = new QCheckBox(tr("auto"), body);
  autoColor_->setToolTip(tr("The transfer function's colour at the apex"));
  autoColor_->setObjectName("levoyAutoColor");
  colorRow->addWidget(color_);
  colorRow->addWidget(autoColor_);
  form->addRow(tr("Base intensity"), base_);
  form->addRow(tr("Radius"), radius_);
  form->addRow(tr("Opacity"), opacity_);
  form->addRow(tr("Colour"), colorRow);
  layout->addLayout(form);
  useMode_ = new QPushButton(tr("Render this side in Levoy mode"), body);
  useMode_->setObjectName("levoyUseMode");
  layout->addWidget(useMode_);
  setScrollingWidget(this, body);

  connect(side_, &QComboBox::currentIndexChanged, this, &LevoyDock::refresh);
  connect(planeSide_, &QComboBox::currentIndexChanged, this, &LevoyDock::refresh);
  connect(editor_, &LevoyTriangleEditor::edited, this, [this](double base, double radius, bool dragging) {
    if (dragging && dragKey_ < 0) {
      dragKey_ = nextMergeKey();
      emit interacting(true);
    }
    const double lo = document_->valueMin(), hi = document_->valueMax();
    edit([&](SideLook& l) {
      setLevoyApex(l, base, lo, hi);
      setLevoyRadius(l, radius);
    }, dragKey_, tr("Move Levoy triangle"));
  });
  connect(editor_, &LevoyTriangleEditor::dragFinished, this, [this] {
    dragKey_ = -1;
    emit interacting(false);
  });
  connect(base_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    const double lo = document_->valueMin(), hi = document_->valueMax();
    edit([&](SideLook& l) { setLevoyApex(l, v, lo, hi); }, -1, tr("Levoy base intensity"));
  });
  connect(radius_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    edit([&](SideLook& l) { setLevoyRadius(l, v); }, -1, tr("Levoy radius"));
  });
  connect(opacity_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    edit([&](SideLook& l) { l.levoyOpacity = static_cast<float>(std::clamp(v, 0.0, 1.0)); }, -1, tr("Levoy opacity"));
  });
  connect(autoColor_, &QCheckBox::toggled, this, [this](bool on) {
    edit([&](SideLook& l) {
      if (on) l.levoyColor.reset();
      else if (!l.levoyColor) l.levoyColor = Rgb{1.0f, 1.0f, 1.0f};
    }, -1, tr("Levoy colour"));
  });
  connect(color_, &QPushButton::clicked, this, [this] {
    const Rgb c = look().levoyColor.value_or(Rgb{1.0f, 1.0f, 1.0f});
    const QColor picked = QColorDialog::getColor(QColor::fromRgbF(c[0], c[1], c[2]), this, tr("Levoy colour"));
    if (!picked.isValid()) return;
    edit([&](SideLook& l) {
      setLevoyColor(l, {float(picked.redF()), float(picked.greenF()), float(picked.blueF())}, l.levoyOpacity);
    }, -1, tr("Levoy colour"));
  });
  connect(useMode_, &QPushButton::clicked, this, [this] {
    const int side = side_->currentData().toInt();
    SideSettings s = document_->session().sides[static_cast<std::size_t>(side)];
    (planeSide_->currentData().toInt() == 0 ? s.mode : s.backMode) = core::RenderMode::Levoy;
    document_->setSide(side, s);
  });
  connect(document_, &Document::propertyChanged, this, &LevoyDock::refresh);
  connect(document_, &Document::volumeChanged, this, &LevoyDock::refreshHistogram);
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible) refreshHistogram();
  });
  refreshHistogram();
}

void LevoyDock::showTriangle(int side, int planeSide) {
  side_->setCurrentIndex(side_->findData(side));
  planeSide_->setCurrentIndex(planeSide_->findData(planeSide));
  show();
  raise();
}

const SideLook& LevoyDock::look() const {
  const SideSettings& s = document_->session().sides[static_cast<std::size_t>(side_->currentData().toInt())];
  return planeSide_->currentData().toInt() == 0 ? s.front : s.back;
}

void LevoyDock::edit(const std::function<void(SideLook&)>& change, int mergeKey, const QString& text) {
  const std::size_t side = static_cast<std::size_t>(side_->currentData().toInt());
  const bool front = planeSide_->currentData().toInt() == 0;
  pushSessionEdit(undo_, document_, SessionPart::Looks, text, [&](Session& s) {
    change(front ? s.sides[side].front : s.sides[side].back);
  }, mergeKey);
}

void LevoyDock::refreshHistogram() {
  // Computed once per volume by the document (app layer), only when this dock is shown.
  if (document_->hasVolume() && isVisible()) {
    editor_->setHistogram(document_->gradientHistogram(), document_->valueMin(), document_->valueMax());
  }
  refresh();
}

void LevoyDock::refresh() {
  const SideLook& l = look();
  const double lo = document_->valueMin(), hi = document_->valueMax();
  const double base = !std::isnan(l.levoyBase) ? l.levoyBase : !std::isnan(l.isoValue) ? l.isoValue : 0.5 * (lo + hi);
  const SideSettings& s = document_->session().sides[static_cast<std::size_t>(side_->currentData().toInt())];
  const TransferFunction& tf = document_->session().tf(planeSide_->currentData().toInt() == 0 ? s.frontTransfer : s.backTransfer);
  const ColorPoint c = tf.colorAt(base);
  const Rgb color = l.levoyColor.value_or(Rgb{float(c.r), float(c.g), float(c.b)});
  if (dragKey_ < 0) editor_->setTriangle(base, l.levoyRadiusFraction, color, l.levoyOpacity);
  const QSignalBlocker b1(base_), b2(radius_), b3(opacity_), b4(autoColor_);
  base_->setRange(lo, hi);
  base_->setValue(base);
  base_->setSpecialValueText(QString());
  radius_->setValue(l.levoyRadiusFraction);
  opacity_->setValue(l.levoyOpacity);
  autoColor_->setChecked(!l.levoyColor);
  color_->setEnabled(l.levoyColor.has_value());
  color_->setStyleSheet(QString("background-color: %1").arg(QColor::fromRgbF(color[0], color[1], color[2]).name()));
  const core::RenderMode m = planeSide_->currentData().toInt() == 0 ? s.mode : s.backMode;
  // A mapper without Levoy's mode (VTK's) would render the side composite: no button for it.
  const MapperEntry* mapper = findMapper(s.mapper);
  const bool canLevoy = !mapper || mapper->supports(core::RenderMode::Levoy);
  useMode_->setEnabled(canLevoy && m != core::RenderMode::Levoy);
  useMode_->setToolTip(canLevoy ? QString()
                                : tr("%1 has no Levoy mode: pick VoxLab's ray caster for this side above the view")
                                      .arg(QString::fromStdString(mapper->label)));
}

} // namespace voxlab
