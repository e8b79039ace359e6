#include "InfoDock.h"

#include "DockControls.h"

#include "Document.h"
#include "HistogramWidget.h"

#include <QLabel>
#include <QVBoxLayout>

namespace voxlab {

InfoDock::InfoDock(Document* document, QWidget* parent)
    : QDockWidget(parent), document_(document) {
  setObjectName("InfoDock");
  setDockTitles(this, tr("Info"), tr("Volume info"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  text_ = new QLabel(tr("No volume loaded"), body);
  text_->setObjectName("infoText");
  text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  text_->setWordWrap(true);
  text_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  histogram_ = new HistogramWidget(body);
  layout->addWidget(text_);
  layout->addWidget(histogram_, 1);
  setScrollingWidget(this, body);
  connect(document_, &Document::volumeChanged, this, &InfoDock::refresh);
}

void InfoDock::refresh() {
  const VolumeInfo& i = document_->volume().info;
  auto triple = [](const double v[3]) {
    return QString("%1 × %2 × %3").arg(v[0], 0, 'g', 5).arg(v[1], 0, 'g', 5).arg(v[2], 0, 'g', 5);
  };
  QString html = QString("<b>%1</b><br>").arg(QString::fromStdString(document_->volume().displayName).toHtmlEscaped());
  html += tr("Format: %1<br>").arg(QString::fromStdString(i.format));
  html += tr("Dimensions: %1 × %2 × %3<br>").arg(i.dims[0]).arg(i.dims[1]).arg(i.dims[2]);
  html += tr("Spacing: %1<br>").arg(triple(i.spacing));
  html += tr("Origin: %1<br>").arg(triple(i.origin));
  html += tr("Scalar type: %1<br>").arg(QString::fromStdString(i.scalarType));
  html += tr("Value range: %1 … %2<br>").arg(i.range[0], 0, 'g', 6).arg(i.range[1], 0, 'g', 6);
  if (!i.modality.empty()) {
    html += tr("Modality: %1<br>").arg(QString::fromStdString(i.modality));
  }
  if (i.hasWindow) {
    html += tr("Window: level %1, width %2<br>").arg(i.windowLevel).arg(i.windowWidth);
  }
  if (i.histogram.nonFinite > 0) {
    html += tr("Non-finite voxels: %1<br>").arg(i.histogram.nonFinite);
  }
  if (!i.note.empty()) {
    html += QString::fromStdString(i.note).toHtmlEscaped() + "<br>";
  }
  text_->setText(html);
  histogram_->setHistogram(i.histogram);
}

} // namespace voxlab
