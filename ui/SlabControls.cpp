#include "SlabControls.h"

#include "Document.h"
#include "SessionEdit.h"
#include "Slab.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QSettings>
#include <QSignalBlocker>

namespace voxlab {
namespace {
constexpr const char* kThicknessKey = "slab/thickness";
}

SlabControls::SlabControls(Document* document, QUndoStack* undo, QWidget* parent)
    : QWidget(parent), document_(document), undo_(undo) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  enabled_ = new QCheckBox(tr("Slab"), this);
  enabled_->setObjectName("slabEnabled");
  enabled_->setToolTip(tr("Render only a slab of this thickness centred on the cutting plane, on both sides "
                          "(thick-slab MIP, MinIP of the airways). It follows the plane as it moves."));
  thickness_ = new QDoubleSpinBox(this);
  thickness_->setObjectName("slabThickness");
  thickness_->setSuffix(tr(" mm"));
  thickness_->setDecimals(1);
  thickness_->setSingleStep(1.0);
  thickness_->setKeyboardTracking(false);
  thickness_->setToolTip(tr("Slab thickness in world units (millimetres for medical data)"));
  row->addWidget(enabled_);
  row->addWidget(thickness_, 1);

  connect(enabled_, &QCheckBox::toggled, this, [this](bool on) {
    pushSessionEdit(undo_, document_, SessionPart::Plane, on ? tr("Slab on") : tr("Slab off"),
                    [on](Session& s) { s.slab.enabled = on; });
  });
  connect(thickness_, &QDoubleSpinBox::valueChanged, this, [this](double mm) {
    QSettings().setValue(kThicknessKey, mm);
    pushSessionEdit(undo_, document_, SessionPart::Plane, tr("Slab thickness"), [mm](Session& s) { s.slab.thickness = mm; });
  });
  connect(document_, &Document::volumeChanged, this, &SlabControls::fitToVolume);
  connect(document_, &Document::propertyChanged, this, &SlabControls::refresh);
  fitToVolume();
}

void SlabControls::fitToVolume() {
  // A new volume: the thickness the user last chose, else the data's default, within its extent.
  if (!document_->hasVolume()) return refresh();
  const VolumeInfo& info = document_->volume().info;
  const QVariant saved = QSettings().value(kThicknessKey);
  const double mm = clampSlabThickness(saved.isValid() ? saved.toDouble() : defaultSlabThickness(info), info);
  if (document_->session().slab.thickness != mm) {
    Session s = document_->session();
    s.slab.thickness = mm;
    document_->setSession(s); // not an edit to undo: what the volume opens with
  }
  refresh();
}

void SlabControls::refresh() {
  const QSignalBlocker b0(enabled_), b1(thickness_);
  const SlabSettings& slab = document_->session().slab;
  const double top = document_->hasVolume() ? maxSlabThickness(document_->volume().info) : kDefaultCtSlabThickness;
  thickness_->setRange(kMinSlabThickness, top);
  thickness_->setValue(slab.thickness);
  enabled_->setChecked(slab.enabled);
  thickness_->setEnabled(document_->hasVolume());
  enabled_->setEnabled(document_->hasVolume());
}

} // namespace voxlab
