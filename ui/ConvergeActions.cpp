#include "ConvergeActions.h"

#include "ComparisonView.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QMenu>
#include <QSettings>
#include <QSpinBox>

#include <algorithm>

namespace voxlab {
namespace {
constexpr int kDefaultFrames = 64;
constexpr double kDefaultThreshold = 0.25; // RMS change of the average, 8-bit units

void apply(ComparisonView* view) {
  QSettings s;
  view->scene().setConverge(s.value("view/converge", false).toBool(),
                            std::clamp(s.value("view/convergeFrames", kDefaultFrames).toInt(), 2, 1024),
                            std::clamp(s.value("view/convergeThreshold", kDefaultThreshold).toDouble(), 0.0, 64.0));
  view->render();
}

void editSettings(ComparisonView* view, QWidget* parent) {
  QDialog dialog(parent);
  dialog.setWindowTitle(QObject::tr("Converge Settings"));
  auto* form = new QFormLayout(&dialog);
  QSettings s;
  auto* frames = new QSpinBox(&dialog);
  frames->setRange(2, 1024);
  frames->setValue(std::clamp(s.value("view/convergeFrames", kDefaultFrames).toInt(), 2, 1024));
  frames->setToolTip(QObject::tr("Frames averaged at most while the camera rests"));
  auto* threshold = new QDoubleSpinBox(&dialog);
  threshold->setRange(0.0, 64.0);
  threshold->setDecimals(2);
  threshold->setSingleStep(0.05);
  threshold->setValue(std::clamp(s.value("view/convergeThreshold", kDefaultThreshold).toDouble(), 0.0, 64.0));
  threshold->setToolTip(QObject::tr("Stop once a frame changes the average by less than this (RMS, 8-bit units); 0: use every frame"));
  form->addRow(QObject::tr("Frames at most"), frames);
  form->addRow(QObject::tr("Stop below change"), threshold);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  s.setValue("view/convergeFrames", frames->value());
  s.setValue("view/convergeThreshold", threshold->value());
  apply(view);
}
} // namespace

void addConvergeActions(QMenu* menu, ComparisonView* view, QWidget* parent) {
  QAction* on = menu->addAction(QObject::tr("Con&verge While Still"));
  on->setObjectName("convergeAction");
  on->setShortcut(QKeySequence(QObject::tr("Ctrl+R")));
  on->setCheckable(true);
  on->setChecked(QSettings().value("view/converge", false).toBool());
  on->setToolTip(QObject::tr("Our mapper keeps refining a resting view toward the reference (jittered rays and samples, "
                             "averaged on a worker); VTK's sides are unchanged"));
  QObject::connect(on, &QAction::toggled, view, [view](bool checked) {
    QSettings().setValue("view/converge", checked);
    apply(view);
  });
  QAction* settings = menu->addAction(QObject::tr("Converge Se&ttings…"));
  settings->setObjectName("convergeSettingsAction");
  QObject::connect(settings, &QAction::triggered, view, [view, parent] { editSettings(view, parent); });
  apply(view);
}

} // namespace voxlab
