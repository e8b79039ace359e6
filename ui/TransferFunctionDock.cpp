#include "TransferFunctionDock.h"

#include "DockControls.h"
#include "LastFolder.h"
#include "Document.h"
#include "SessionEdit.h"
#include "TransferFunctionEditor.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QJsonDocument>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>

namespace voxlab {

TransferFunctionDock::TransferFunctionDock(Document* document, QUndoStack* undo, QWidget* parent)
    : QDockWidget(parent), document_(document), undo_(undo) {
  setObjectName("TransferFunctionDock");
  setDockTitles(this, tr("Transfer"), tr("Transfer function"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* top = new QHBoxLayout;
  static_assert(static_cast<int>(TransferChoice::Front) == 0 && static_cast<int>(TransferChoice::Back) == 1);
  which_ = makePairCombo(body, "tfWhich", tr("Front function"), tr("Back function"));
  log_ = new QCheckBox(tr("Log counts"), body);
  log_->setObjectName("tfLogCounts");
  log_->setChecked(QSettings().value("tf/logCounts", true).toBool());
  top->addWidget(which_, 1);
  top->addWidget(log_);
  layout->addLayout(top);

  editor_ = new TransferFunctionEditor(body);
  editor_->setObjectName("tfEditor");
  editor_->setLogCounts(log_->isChecked());
  layout->addWidget(editor_, 1);

  // Value and colour, then opacity: two short rows, so a wide data range (CT: -1024.000) does not
  // widen the dock.
  auto* numbers = new QGridLayout;
  position_ = new QDoubleSpinBox(body);
  position_->setObjectName("tfPosition");
  position_->setDecimals(3);
  position_->setKeyboardTracking(false);
  opacity_ = new QDoubleSpinBox(body);
  opacity_->setObjectName("tfOpacity");
  opacity_->setRange(0.0, 1.0);
  opacity_->setSingleStep(0.01);
  opacity_->setDecimals(3);
  opacity_->setKeyboardTracking(false);
  color_ = new QPushButton(tr("Colour…"), body);
  color_->setObjectName("tfColor");
  numbers->addWidget(new QLabel(tr("Value"), body), 0, 0);
  numbers->addWidget(position_, 0, 1);
  numbers->addWidget(color_, 0, 2);
  numbers->addWidget(new QLabel(tr("Opacity"), body), 1, 0);
  numbers->addWidget(opacity_, 1, 1);
  numbers->setColumnStretch(1, 1);
  layout->addLayout(numbers);

  auto* presetRow = new QHBoxLayout;
  presets_ = new QComboBox(body);
  presets_->setObjectName("tfPreset");
  auto* apply = new QPushButton(tr("Apply"), body);
  apply->setObjectName("tfApplyPreset");
  apply->setToolTip(tr("Transfer function, shading and the preset's technique, on both sides"));
  presetRow->addWidget(presets_, 1);
  presetRow->addWidget(apply);
  layout->addLayout(presetRow);

  auto* files = new QHBoxLayout;
  auto* load = new QPushButton(tr("Load…"), body);
  auto* save = new QPushButton(tr("Save…"), body);
  auto* savePreset = new QPushButton(tr("Save as preset…"), body);
  savePreset->setObjectName("tfSavePreset");
  files->addWidget(load);
  files->addWidget(save);
  files->addWidget(savePreset);
  layout->addLayout(files);
  setScrollingWidget(this, body);
  refreshPresets();

  connect(which_, &QComboBox::currentIndexChanged, this, [this] { editor_->select(PointKind::None, -1); refresh(); });
  connect(log_, &QCheckBox::toggled, this, [this](bool on) {
    editor_->setLogCounts(on);
    QSettings().setValue("tf/logCounts", on);
  });
  connect(editor_, &TransferFunctionEditor::edited, this, [this](const TransferFunction& tf, bool dragging) {
    if (dragging && dragKey_ < 0) {
      dragKey_ = nextMergeKey();
      emit interacting(true);
    }
    commit(tf, dragKey_, tr("Edit transfer function"));
  });
  connect(editor_, &TransferFunctionEditor::dragFinished, this, [this] {
    dragKey_ = -1;
    emit interacting(false);
  });
  connect(editor_, &TransferFunctionEditor::selectionChanged, this, &TransferFunctionDock::refreshNumbers);
  connect(position_, &QDoubleSpinBox::valueChanged, this, &TransferFunctionDock::numbersEdited);
  connect(opacity_, &QDoubleSpinBox::valueChanged, this, &TransferFunctionDock::numbersEdited);
  connect(color_, &QPushButton::clicked, this, &TransferFunctionDock::pickColor);
  connect(apply, &QPushButton::clicked, this, [this] {
    applyPresetWithUndo(undo_, document_, presets_->currentData().toString().toStdString());
  });
  connect(save, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save Transfer Function"), inLastFolder("transfer.json"),
                                                      tr("JSON (*.json)"));
    rememberFolder(path);
    QString error;
    if (!path.isEmpty() && !saveFunction(path, error)) QMessageBox::warning(this, tr("Save failed"), error);
  });
  connect(load, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load Transfer Function"), lastFolder(), tr("JSON (*.json)"));
    rememberFolder(path);
    QString error;
    if (!path.isEmpty() && !loadFunction(path, error)) QMessageBox::warning(this, tr("Load failed"), error);
  });
  connect(savePreset, &QPushButton::clicked, this, [this] {
    bool ok = false;
    const QString id = QInputDialog::getText(this, tr("Save as Preset"), tr("Preset id (letters, digits, - and _):"),
                                             QLineEdit::Normal, "my-preset", &ok);
    if (!ok) return;
    TransferPreset p = document_->session().tf(which()).toPreset(id.toStdString(), id.toStdString());
    const SideSettings& s = document_->session().sides[0];
    p.shade = s.shading.enabled;
    p.ambient = s.shading.ambient;
    p.diffuse = s.shading.diffuse;
    p.specular = s.shading.specular;
    p.specularPower = s.shading.specularPower;
    p.linearInterpolation = s.linearInterpolation;
    p.mode = s.mode;
    p.stepVoxels = s.stepVoxels;
    p.interactive = s.interactive;
    QString error;
    if (!saveUserPreset(p, error)) {
      QMessageBox::warning(this, tr("Save failed"), error);
      return;
    }
    refreshPresets();
    presets_->setCurrentIndex(presets_->findData(id));
  });
  connect(document_, &Document::propertyChanged, this, &TransferFunctionDock::refresh);
  connect(document_, &Document::volumeChanged, this, [this] {
    editor_->setHistogram(document_->volume().info.histogram);
    refresh();
  });
  refresh();
}

TransferChoice TransferFunctionDock::which() const {
  return static_cast<TransferChoice>(which_->currentData().toInt());
}

void TransferFunctionDock::setWhich(TransferChoice which) {
  which_->setCurrentIndex(which_->findData(static_cast<int>(which)));
}

void TransferFunctionDock::refresh() {
  if (dragKey_ < 0) editor_->setFunction(document_->session().tf(which()));
  {
    const QSignalBlocker blockPresets(presets_);
    const int preset = presets_->findData(QString::fromStdString(document_->presetId()));
    if (preset >= 0) presets_->setCurrentIndex(preset);
  }
  const QSignalBlocker block(position_);
  position_->setRange(document_->valueMin(), document_->valueMax());
  refreshNumbers();
}

void TransferFunctionDock::refreshPresets() {
  const QSignalBlocker block(presets_);
  presets_->clear();
  for (const auto& p : builtinPresets()) presets_->addItem(QString::fromStdString(p.name), QString::fromStdString(p.id));
  for (const auto& p : userPresets()) {
    presets_->addItem(tr("%1 (user)").arg(QString::fromStdString(p.name)), QString::fromStdString(p.id));
  }
}

void TransferFunctionDock::refreshNumbers() {
  const TransferFunction& tf = editor_->function();
  const PointKind kind = editor_->selectedKind();
  const int i = editor_->selectedIndex();
  const QSignalBlocker b1(position_), b2(opacity_);
  position_->setEnabled(kind != PointKind::None);
  opacity_->setEnabled(kind == PointKind::Opacity);
  color_->setEnabled(kind == PointKind::Color);
  if (kind == PointKind::Opacity) {
    position_->setValue(tf.opacity()[static_cast<std::size_t>(i)].x);
    opacity_->setValue(tf.opacity()[static_cast<std::size_t>(i)].a);
  } else if (kind == PointKind::Color) {
    position_->setValue(tf.color()[static_cast<std::size_t>(i)].x);
  }
}

void TransferFunctionDock::commit(const TransferFunction& tf, int mergeKey, const QString& text) {
  const TransferChoice w = which();
  pushSessionEdit(undo_, document_, SessionPart::Transfer, text, [&](Session& s) { s.tf(w) = tf; }, mergeKey);
}

void TransferFunctionDock::numbersEdited() {
  TransferFunction tf = editor_->function();
  const int i = editor_->selectedIndex();
  if (editor_->selectedKind() == PointKind::Opacity) {
    tf.moveOpacity(i, {position_->value(), opacity_->value()});
  } else if (editor_->selectedKind() == PointKind::Color) {
    ColorPoint c = tf.color()[static_cast<std::size_t>(i)];
    c.x = position_->value();
    tf.moveColor(i, c);
  } else {
    return;
  }
  commit(tf, -1, tr("Edit transfer-function point"));
}

void TransferFunctionDock::pickColor() {
  if (editor_->selectedKind() != PointKind::Color) return;
  TransferFunction tf = editor_->function();
  const int i = editor_->selectedIndex();
  ColorPoint c = tf.color()[static_cast<std::size_t>(i)];
  const QColor picked = QColorDialog::getColor(QColor::fromRgbF(float(c.r), float(c.g), float(c.b)), this);
  if (!picked.isValid()) return;
  tf.moveColor(i, {c.x, picked.redF(), picked.greenF(), picked.blueF()});
  commit(tf, -1, tr("Change colour"));
}

bool TransferFunctionDock::saveFunction(const QString& path, QString& error) const {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly)) {
    error = tr("cannot write %1: %2").arg(path, f.errorString());
    return false;
  }
  f.write(QJsonDocument(document_->session().tf(which()).toJson()).toJson());
  if (!f.commit()) {
    error = tr("cannot write %1: %2").arg(path, f.errorString());
    return false;
  }
  return true;
}

bool TransferFunctionDock::loadFunction(const QString& path, QString& error) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    error = tr("cannot read %1: %2").arg(path, f.errorString());
    return false;
  }
  QJsonParseError pe;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
  if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
    error = tr("%1 is not a transfer function: invalid JSON (%2)").arg(path, pe.errorString());
    return false;
  }
  TransferFunction tf;
  QString why;
  if (!TransferFunction::fromJson(doc.object(), document_->valueMin(), document_->valueMax(), tf, why)) {
    error = tr("%1 is not a transfer function: %2").arg(path, why);
    return false;
  }
  commit(tf, -1, tr("Load transfer function"));
  return true;
}

} // namespace voxlab
