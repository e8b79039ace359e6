#include "ReferencePanel.h"

#include "SideComparison.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace voxlab {

namespace {
constexpr const char* kSupersampleKey = "comparison/supersample";
// The window's first choice: 2x2 rays per pixel, under half the time of the 3x3 that
// `voxlab render` and the reference request default to (ReferenceRequest).
constexpr int kDefaultSupersample = 2;
} // namespace

ReferencePanel::ReferencePanel(QWidget* parent) : QGroupBox(tr("Reference"), parent) {
  setObjectName("comparisonReferencePanel");
  auto* v = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  render_ = new QPushButton(tr("Render Reference…"), this);
  render_->setObjectName("comparisonReference");
  render_->setToolTip(tr("Our ray caster, converged: double precision, 1/%1 of the step, "
                         "Catmull-Rom, supersampled pixels. Seconds to minutes.")
                          .arg(qRound(1.0 / ReferenceRequest{}.stepScale)));
  supersample_ = new QSpinBox(this);
  supersample_->setObjectName("comparisonSupersample");
  supersample_->setRange(1, 4);
  supersample_->setValue(QSettings().value(kSupersampleKey, kDefaultSupersample).toInt());
  supersample_->setPrefix(tr("rays per pixel "));
  supersample_->setSuffix(tr("²"));
  row->addWidget(render_, 1);
  row->addWidget(supersample_);
  v->addLayout(row);
  status_ = new QLabel(tr("No reference yet."), this);
  status_->setObjectName("comparisonReferenceStatus");
  status_->setWordWrap(true);
  v->addWidget(status_);
  connect(supersample_, &QSpinBox::valueChanged, this, [](int n) { QSettings().setValue(kSupersampleKey, n); });
  connect(render_, &QPushButton::clicked, this, &ReferencePanel::renderRequested);
}

int ReferencePanel::supersample() const { return supersample_->value(); }
void ReferencePanel::setStatus(const QString& text) { status_->setText(text); }

} // namespace voxlab
