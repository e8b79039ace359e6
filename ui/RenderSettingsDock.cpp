#include "RenderSettingsDock.h"

#include "Document.h"
#include "DockControls.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QThread>

namespace voxlab {
namespace {
QDoubleSpinBox* coefficient(QWidget* parent, const char* name, double max, double step) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(name);
  s->setRange(0.0, max);
  s->setSingleStep(step);
  s->setDecimals(2);
  s->setKeyboardTracking(false);
  return s;
}
} // namespace

RenderSettingsDock::RenderSettingsDock(Document* document, QUndoStack* undo, QWidget* parent)
    : QDockWidget(parent), document_(document), undo_(undo) {
  setObjectName("RenderSettingsDock");
  setDockTitles(this, tr("Settings"), tr("Render settings"));
  auto* body = new QWidget(this);
  auto* form = new QFormLayout(body);
  auto* top = new QHBoxLayout;
  side_ = makeViewSideCombo(body, "settingsSide");
  linked_ = new QCheckBox(tr("Link left and right"), body);
  linked_->setObjectName("settingsLinked");
  top->addWidget(side_);
  top->addWidget(linked_);
  form->addRow(top);
  mode_ = new QComboBox(body);
  mode_->setObjectName("settingsMode");
  fillModeCombo(mode_);
  form->addRow(tr("Mode"), mode_);
  buildModeParameters(body, form);
  shade_ = new QCheckBox(tr("Phong shading"), body);
  shade_->setObjectName("settingsShade");
  form->addRow(shade_);
  ambient_ = coefficient(body, "settingsAmbient", 1.0, 0.05);
  diffuse_ = coefficient(body, "settingsDiffuse", 1.0, 0.05);
  specular_ = coefficient(body, "settingsSpecular", 1.0, 0.05);
  power_ = coefficient(body, "settingsSpecularPower", 128.0, 1.0);
  form->addRow(tr("Ambient"), ambient_);
  form->addRow(tr("Diffuse"), diffuse_);
  form->addRow(tr("Specular"), specular_);
  form->addRow(tr("Specular power"), power_);
  interpolation_ = new QComboBox(body);
  interpolation_->setObjectName("settingsInterpolation");
  interpolation_->addItem(tr("Trilinear"), true);
  interpolation_->addItem(tr("Nearest"), false);
  form->addRow(tr("Interpolation"), interpolation_);
  step_ = coefficient(body, "settingsStep", 8.0, 0.05);
  step_->setSpecialValueText(tr("auto (half a voxel)"));
  step_->setSuffix(tr(" voxels"));
  form->addRow(tr("Sample step"), step_);
  interactive_ = new QCheckBox(tr("Coarser while moving"), body);
  interactive_->setObjectName("settingsInteractive");
  form->addRow(interactive_);
  imageFactor_ = new QSpinBox(body);
  imageFactor_->setObjectName("settingsImageFactor");
  imageFactor_->setRange(1, 8);
  imageFactor_->setPrefix(tr("1/"));
  imageFactor_->setKeyboardTracking(false);
  form->addRow(tr("Image resolution"), imageFactor_);
  stepFactor_ = coefficient(body, "settingsStepFactor", 8.0, 0.5);
  stepFactor_->setMinimum(1.0);
  stepFactor_->setPrefix(tr("× "));
  form->addRow(tr("Step while moving"), stepFactor_);
  threads_ = new QSpinBox(body);
  threads_->setObjectName("settingsThreads");
  threads_->setRange(0, std::max(1, QThread::idealThreadCount()) * 2);
  threads_->setSpecialValueText(tr("all cores"));
  threads_->setKeyboardTracking(false);
  form->addRow(tr("Threads (VoxLab)"), threads_);
  setScrollingWidget(this, body);

  connect(side_, &QComboBox::currentIndexChanged, this, &RenderSettingsDock::refresh);
  connect(linked_, &QCheckBox::toggled, this, [this](bool on) {
    Session s = document_->session();
    s.linked = on;
    if (on) { // linking copies the shown side's settings to the other, keeping its mapper
      const std::size_t from = static_cast<std::size_t>(side_->currentData().toInt());
      const std::string otherMapper = s.sides[1 - from].mapper;
      s.sides[1 - from] = s.sides[from];
      s.sides[1 - from].mapper = otherMapper;
    }
    document_->setSession(s);
  });
  connect(mode_, &QComboBox::currentIndexChanged, this, [this] {
    const auto m = static_cast<core::RenderMode>(mode_->currentData().toInt());
    edit([m](SideSettings& s) { s.mode = m; });
  });
  connect(shade_, &QCheckBox::toggled, this, [this](bool on) { edit([on](SideSettings& s) { s.shading.enabled = on; }); });
  auto number = [this](QDoubleSpinBox* box, double ShadingSettings::*member) {
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, member](double v) {
      edit([=](SideSettings& s) { s.shading.*member = v; });
    });
  };
  number(ambient_, &ShadingSettings::ambient);
  number(diffuse_, &ShadingSettings::diffuse);
  number(specular_, &ShadingSettings::specular);
  number(power_, &ShadingSettings::specularPower);
  connect(interpolation_, &QComboBox::currentIndexChanged, this, [this] {
    const bool linear = interpolation_->currentData().toBool();
    edit([linear](SideSettings& s) { s.linearInterpolation = linear; });
  });
  connect(step_, &QDoubleSpinBox::valueChanged, this, [this](double v) { edit([v](SideSettings& s) { s.stepVoxels = v; }); });
  connect(interactive_, &QCheckBox::toggled, this, [this](bool on) { edit([on](SideSettings& s) { s.interactive = on; }); });
  connect(imageFactor_, &QSpinBox::valueChanged, this, [this](int v) {
    edit([v](SideSettings& s) { s.interactiveImageFactor = v; });
  });
  connect(stepFactor_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    edit([v](SideSettings& s) { s.interactiveStepFactor = v; });
  });
  connect(threads_, &QSpinBox::valueChanged, this, [this](int v) { edit([v](SideSettings& s) { s.threads = v; }); });
  connect(document_, &Document::propertyChanged, this, &RenderSettingsDock::refresh);
  connect(document_, &Document::volumeChanged, this, &RenderSettingsDock::refresh); // the iso value's range
  refresh();
}

void RenderSettingsDock::edit(const std::function<void(SideSettings&)>& change) {
  Session s = document_->session();
  const int shown = side_->currentData().toInt();
  for (int i = 0; i < 2; ++i) {
    if (i == shown || s.linked) change(s.side(i));
  }
  document_->setSession(s);
}

void RenderSettingsDock::refresh() {
  const Session& session = document_->session();
  const SideSettings& s = session.sides[static_cast<std::size_t>(side_->currentData().toInt())];
  const QSignalBlocker b0(linked_), b1(mode_), b2(shade_), b3(ambient_), b4(diffuse_), b5(specular_), b6(power_),
      b7(interpolation_), b8(step_), b9(interactive_), b10(imageFactor_), b11(stepFactor_), b12(threads_);
  linked_->setChecked(session.linked);
  mode_->setCurrentIndex(mode_->findData(static_cast<int>(s.mode)));
  shade_->setChecked(s.shading.enabled);
  ambient_->setValue(s.shading.ambient);
  diffuse_->setValue(s.shading.diffuse);
  specular_->setValue(s.shading.specular);
  power_->setValue(s.shading.specularPower);
  for (QDoubleSpinBox* box : {ambient_, diffuse_, specular_, power_}) box->setEnabled(s.shading.enabled);
  interpolation_->setCurrentIndex(s.linearInterpolation ? 0 : 1);
  step_->setValue(s.stepVoxels);
  interactive_->setChecked(s.interactive);
  imageFactor_->setValue(s.interactiveImageFactor);
  stepFactor_->setValue(s.interactiveStepFactor);
  imageFactor_->setEnabled(s.interactive);
  stepFactor_->setEnabled(s.interactive);
  threads_->setValue(s.threads);
  refreshModeParameters();
}

} // namespace voxlab
