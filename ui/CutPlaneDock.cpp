#include "CutPlaneDock.h"

#include "Document.h"
#include "DockControls.h"
#include "vtk/MapperCatalog.h"
#include "SessionEdit.h"
#include "SlabControls.h"

#include <QCheckBox>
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
  layout->addWidget(new SlabControls(document_, undo_, body)); // thick-slab MIP/MinIP around the plane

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
  const double limit = offsetLimit();
  const QSignalBlocker b0(enabled_), b1(normal_[0]), b2(normal_[1]), b3(normal_[2]), b4(offset_), b5(offsetSlider_),
      b6(mode_), b10(transfer_);
  enabled_->setChecked(p.enabled);
  for (int i = 0; i < 3; ++i) normal_[i]->setValue(p.normal[i]);
  offset_->setRange(-limit, limit);
  offset_->setValue(p.offset);
  offsetSlider_->setValue(static_cast<int>(std::lround(p.offset / limit * kSliderSteps)));
  mode_->setCurrentIndex(mode_->findData(static_cast<int>(front ? s.mode : s.backMode)));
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
