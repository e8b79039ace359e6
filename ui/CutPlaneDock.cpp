#include "CutPlaneDock.h"

#include "Document.h"
#include "DockControls.h"
#include "vtk/MapperCatalog.h"
#include "SessionEdit.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace voxlab {
namespace {
constexpr int kSliderSteps = 1000;
}

CutPlaneDock::CutPlaneDock(Document* document, QUndoStack* undo, QWidget* parent)
    : QDockWidget(parent), document_(document), undo_(undo) {
  setObjectName("CutPlaneDock");
  setDockTitles(this, tr("Plane"), tr("Cutting plane"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  enabled_ = new QCheckBox(tr("Cut the volume"), body);
  enabled_->setObjectName("planeEnabled");
  layout->addWidget(enabled_);
  auto* form = new QFormLayout;
  auto* normalRow = new QHBoxLayout;
  const char* names[3] = {"planeNx", "planeNy", "planeNz"};
  for (int i = 0; i < 3; ++i) {
    normal_[i] = new QDoubleSpinBox(body);
    normal_[i]->setObjectName(names[i]);
    normal_[i]->setRange(-1.0, 1.0);
    normal_[i]->setSingleStep(0.1);
    normal_[i]->setDecimals(3);
    normal_[i]->setKeyboardTracking(false);
    normalRow->addWidget(normal_[i]);
  }
  form->addRow(tr("Normal"), normalRow);
  auto* axisRow = new QHBoxLayout;
  for (int axis = 0; axis < 3; ++axis) {
    auto* b = new QPushButton(QString("XYZ"[axis]), body);
    b->setToolTip(tr("Normal along %1").arg(QChar("XYZ"[axis])));
    axisRow->addWidget(b);
    connect(b, &QPushButton::clicked, this, [this, axis] {
      editPlane([&](CutPlaneSettings& p) { p.setNormal(axis == 0, axis == 1, axis == 2); }, -1, tr("Plane normal"));
    });
  }
  form->addRow(tr("Along"), axisRow);
  auto* offsetRow = new QHBoxLayout;
  offsetSlider_ = new QSlider(Qt::Horizontal, body);
  offsetSlider_->setObjectName("planeOffsetSlider");
  offsetSlider_->setRange(-kSliderSteps, kSliderSteps);
  offset_ = new QDoubleSpinBox(body);
  offset_->setObjectName("planeOffset");
  offset_->setDecimals(2);
  offset_->setKeyboardTracking(false);
  offsetRow->addWidget(offsetSlider_, 1);
  offsetRow->addWidget(offset_);
  form->addRow(tr("Offset"), offsetRow);
  layout->addLayout(form);

  auto* sides = new QGroupBox(tr("Per side"), body);
  auto* sideForm = new QFormLayout(sides);
  auto* which = new QHBoxLayout;
  side_ = makeViewSideCombo(sides, "planeViewSide");
  planeSide_ = makePlaneSideCombo(sides, "planeSide");
  which->addWidget(side_);
  which->addWidget(planeSide_);
  sideForm->addRow(which);
  mode_ = new QComboBox(sides);
  mode_->setObjectName("planeMode");
  fillModeCombo(mode_);
  sideForm->addRow(tr("Mode"), mode_);
  auto* isoRow = new QHBoxLayout;
  autoIso_ = new QCheckBox(tr("auto"), sides);
  autoIso_->setObjectName("planeIsoAuto");
  autoIso_->setToolTip(tr("Where the opacity first reaches half its peak"));
  iso_ = new QDoubleSpinBox(sides);
  iso_->setObjectName("planeIso");
  iso_->setDecimals(3);
  iso_->setKeyboardTracking(false);
  isoRow->addWidget(autoIso_);
  isoRow->addWidget(iso_, 1);
  sideForm->addRow(tr("Iso value"), isoRow);
  auto* colorRow = new QHBoxLayout;
  autoIsoColor_ = new QCheckBox(tr("auto"), sides);
  autoIsoColor_->setToolTip(tr("The transfer function's colour at the iso value"));
  autoIsoColor_->setObjectName("planeIsoColorAuto");
  isoColor_ = new QPushButton(tr("Colour…"), sides);
  isoColor_->setObjectName("planeIsoColor");
  colorRow->addWidget(isoColor_);
  colorRow->addWidget(autoIsoColor_);
  sideForm->addRow(tr("Iso colour"), colorRow);
  transfer_ = makePairCombo(sides, "planeTransfer", tr("Front transfer function"), tr("Back transfer function"));
  sideForm->addRow(tr("Transfer"), transfer_);
  sideHint_ = new QLabel(sides);
  sideHint_->setObjectName("planeSideHint");
  sideHint_->setWordWrap(true);
  sideHint_->setStyleSheet("color: #c08000");
  sideForm->addRow(sideHint_);
  layout->addWidget(sides);
  layout->addStretch(1);
  setScrollingWidget(this, body);

  connect(enabled_, &QCheckBox::toggled, this, [this](bool on) {
    editPlane([&](CutPlaneSettings& p) { p.enabled = on; }, -1, on ? tr("Cut on") : tr("Cut off"));
  });
  for (int i = 0; i < 3; ++i) {
    connect(normal_[i], &QDoubleSpinBox::valueChanged, this, [this] {
      editPlane([&](CutPlaneSettings& p) { p.setNormal(normal_[0]->value(), normal_[1]->value(), normal_[2]->value()); },
                -1, tr("Plane normal"));
    });
  }
  connect(offset_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    editPlane([&](CutPlaneSettings& p) { p.offset = v; }, dragKey_, tr("Plane offset"));
  });
  connect(offsetSlider_, &QSlider::sliderPressed, this, [this] {
    dragKey_ = nextMergeKey();
    emit interacting(true);
  });
  connect(offsetSlider_, &QSlider::sliderReleased, this, [this] {
    dragKey_ = -1;
    emit interacting(false);
  });
  connect(offsetSlider_, &QSlider::valueChanged, this, [this](int v) {
    offset_->setValue(offsetLimit() * v / kSliderSteps); // through the spin box's edit
  });
  connect(side_, &QComboBox::currentIndexChanged, this, &CutPlaneDock::refresh);
  connect(planeSide_, &QComboBox::currentIndexChanged, this, &CutPlaneDock::refresh);
  connect(mode_, &QComboBox::currentIndexChanged, this, [this] {
    // The mode is a render setting (not undone with the plane), like the view's mode picker.
    const int side = side_->currentData().toInt();
    SideSettings s = document_->session().sides[static_cast<std::size_t>(side)];
    (planeSide_->currentData().toInt() == 0 ? s.mode : s.backMode) =
        static_cast<core::RenderMode>(mode_->currentData().toInt());
    document_->setSide(side, s);
  });
  connect(autoIso_, &QCheckBox::toggled, this, [this](bool on) {
    const float v = static_cast<float>(iso_->value());
    editLook([&](SideSettings&, SideLook& l) { l.isoValue = on ? std::numeric_limits<float>::quiet_NaN() : v; },
             tr("Iso value"));
  });
  connect(iso_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    editLook([&](SideSettings&, SideLook& l) { l.isoValue = static_cast<float>(v); }, tr("Iso value"));
  });
  connect(autoIsoColor_, &QCheckBox::toggled, this, [this](bool on) {
    editLook([&](SideSettings&, SideLook& l) {
      if (on) l.isoColor.reset();
      else if (!l.isoColor) l.isoColor = Rgb{1.0f, 0.9f, 0.8f};
    }, tr("Iso colour"));
  });
  connect(isoColor_, &QPushButton::clicked, this, [this] {
    const SideSettings& s = document_->session().sides[static_cast<std::size_t>(side_->currentData().toInt())];
    const Rgb c = (planeSide_->currentData().toInt() == 0 ? s.front : s.back).isoColor.value_or(Rgb{1.0f, 0.9f, 0.8f});
    const QColor picked = QColorDialog::getColor(QColor::fromRgbF(c[0], c[1], c[2]), this, tr("Iso colour"));
    if (!picked.isValid()) return;
    editLook([&](SideSettings&, SideLook& l) { l.isoColor = Rgb{float(picked.redF()), float(picked.greenF()), float(picked.blueF())}; },
             tr("Iso colour"));
  });
  connect(transfer_, &QComboBox::currentIndexChanged, this, [this] {
    const auto choice = static_cast<TransferChoice>(transfer_->currentData().toInt());
    const bool front = planeSide_->currentData().toInt() == 0;
    editLook([&](SideSettings& s, SideLook&) { (front ? s.frontTransfer : s.backTransfer) = choice; },
             tr("Transfer function of a plane side"));
  });
  connect(document_, &Document::propertyChanged, this, &CutPlaneDock::refresh);
  connect(document_, &Document::volumeChanged, this, &CutPlaneDock::refresh);
  refresh();
}

double CutPlaneDock::offsetLimit() const {
  // Half the volume's diagonal: every plane that touches the volume is reachable.
  const VolumeInfo& i = document_->volume().info;
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double e = (i.dims[a] - 1) * i.spacing[a];
    d2 += e * e;
  }
  return document_->hasVolume() && d2 > 0 ? 0.5 * std::sqrt(d2) : 1.0;
}

void CutPlaneDock::editPlane(const std::function<void(CutPlaneSettings&)>& change, int mergeKey, const QString& text) {
  pushSessionEdit(undo_, document_, SessionPart::Plane, text, [&](Session& s) { change(s.plane); }, mergeKey);
}

void CutPlaneDock::editLook(const std::function<void(SideSettings&, SideLook&)>& change, const QString& text) {
  const std::size_t side = static_cast<std::size_t>(side_->currentData().toInt());
  const bool front = planeSide_->currentData().toInt() == 0;
  pushSessionEdit(undo_, document_, SessionPart::Looks, text, [&](Session& s) {
    SideSettings& settings = s.sides[side];
    change(settings, front ? settings.front : settings.back);
  });
}

void CutPlaneDock::refresh() {
  const Session& session = document_->session();
  const CutPlaneSettings& p = session.plane;
  const SideSettings& s = session.sides[static_cast<std::size_t>(side_->currentData().toInt())];
  const bool front = planeSide_->currentData().toInt() == 0;
  const SideLook& l = front ? s.front : s.back;
  const double limit = offsetLimit();
  const QSignalBlocker b0(enabled_), b1(normal_[0]), b2(normal_[1]), b3(normal_[2]), b4(offset_), b5(offsetSlider_),
      b6(mode_), b7(autoIso_), b8(iso_), b9(autoIsoColor_), b10(transfer_);
  enabled_->setChecked(p.enabled);
  for (int i = 0; i < 3; ++i) normal_[i]->setValue(p.normal[i]);
  offset_->setRange(-limit, limit);
  offset_->setValue(p.offset);
  offsetSlider_->setValue(static_cast<int>(std::lround(p.offset / limit * kSliderSteps)));
  mode_->setCurrentIndex(mode_->findData(static_cast<int>(front ? s.mode : s.backMode)));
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
  transfer_->setCurrentIndex(transfer_->findData(static_cast<int>(front ? s.frontTransfer : s.backTransfer)));
  // A mapper that ignores the plane (VTK's) has no sides of it: its per-side mode and transfer
  // function would silently do nothing, so they are off and say why.
  const MapperEntry* mapper = findMapper(s.mapper);
  const bool cuts = !mapper || mapper->cutPlane;
  const QString why = cuts ? QString()
                           : tr("%1 ignores the cutting plane: the mode and transfer function per side of "
                                "the plane apply to VoxLab's ray caster only.")
                                 .arg(QString::fromStdString(mapper->label));
  for (QWidget* w : std::initializer_list<QWidget*>{planeSide_, mode_, transfer_}) {
    w->setEnabled(cuts);
    w->setToolTip(why);
  }
  sideHint_->setText(why);
  sideHint_->setVisible(!cuts);
}

} // namespace voxlab
