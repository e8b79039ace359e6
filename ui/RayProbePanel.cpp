#include "RayProbePanel.h"

#include "ComparisonView.h"
#include "VtkViewport.h"

#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include <algorithm>

namespace voxlab {
namespace {
constexpr int kClickSlopPx = 3; // a press and release this close is a click, not a drag
} // namespace

ProbePlot::ProbePlot(QWidget* parent) : QWidget(parent) {
  setMinimumSize(200, 110);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void ProbePlot::setResult(const QString& title, const ProbeResult& result) {
  title_ = title;
  result_ = result;
  update();
}

void ProbePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(24, 26, 30));
  p.setPen(QColor(220, 220, 220));
  const QRect titleRect = rect().adjusted(4, 2, -4, 0);
  p.drawText(titleRect, Qt::AlignLeft | Qt::AlignTop, title_);
  const auto& s = result_.samples;
  if (!result_.available || s.empty()) {
    const QString why = !result_.available ? QString::fromStdString(result_.why)
                                           : (title_.isEmpty() ? QString() : tr("The ray misses the volume."));
    p.drawText(rect().adjusted(8, 18, -8, -4), Qt::AlignCenter | Qt::TextWordWrap,
               why.isEmpty() ? tr("Turn Probe on and click the view") : why);
    return;
  }
  const QRect area = rect().adjusted(6, 18, -6, -16);
  const QRect strip(area.left(), area.bottom() + 3, area.width(), 10);
  const double t0 = s.front().t, t1 = std::max(s.back().t, t0 + 1e-12);
  float vmin = s.front().value, vmax = vmin;
  for (const auto& q : s) {
    vmin = std::min(vmin, q.value);
    vmax = std::max(vmax, q.value);
  }
  const float vspan = std::max(vmax - vmin, 1e-12f);
  auto xOf = [&](double t) { return area.left() + (t - t0) / (t1 - t0) * area.width(); };
  auto yOf = [&](double v) { return area.bottom() - std::clamp(v, 0.0, 1.0) * area.height(); };
  p.setPen(QColor(60, 64, 70));
  p.drawRect(area);
  struct Curve { QColor colour; float ProbePoint::*field; bool scaled; };
  for (const Curve& c : {Curve{QColor(120, 170, 255), &ProbePoint::value, true},
                         Curve{QColor(255, 150, 60), &ProbePoint::opacity, false},
                         Curve{QColor(240, 240, 240), &ProbePoint::a, false}}) {
    QPainterPath path;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double v = c.scaled ? (s[i].*c.field - vmin) / vspan : s[i].*c.field;
      const QPointF pt(xOf(s[i].t), yOf(v));
      if (i == 0) path.moveTo(pt); else path.lineTo(pt);
    }
    p.setPen(QPen(c.colour, 1.2));
    p.drawPath(path);
  }
  // The accumulated colour (un-premultiplied) along the ray.
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double xa = xOf(s[i].t), xb = i + 1 < s.size() ? xOf(s[i + 1].t) : area.right();
    const float a = std::max(s[i].a, 1e-6f);
    const QColor c = QColor::fromRgbF(std::clamp(s[i].r / a, 0.0f, 1.0f), std::clamp(s[i].g / a, 0.0f, 1.0f),
                                      std::clamp(s[i].b / a, 0.0f, 1.0f), std::clamp(s[i].a, 0.0f, 1.0f));
    p.fillRect(QRectF(xa, strip.top(), std::max(1.0, xb - xa), strip.height()), c);
  }
  p.setPen(QColor(200, 200, 200));
  p.drawText(area.adjusted(4, 2, -4, -2), Qt::AlignRight | Qt::AlignTop,
             tr("%1 samples · value %2…%3").arg(s.size()).arg(vmin, 0, 'g', 4).arg(vmax, 0, 'g', 4));
}

RayProbePanel::RayProbePanel(ComparisonView* view, QWidget* parent)
    : QGroupBox(tr("Ray probe"), parent), view_(view) {
  setObjectName("rayProbe");
  auto* v = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  toggle_ = new QPushButton(tr("Probe"), this);
  toggle_->setObjectName("probeToggle");
  toggle_->setCheckable(true);
  toggle_->setToolTip(tr("Click a pixel in the view to plot the samples along its ray "
                         "(Ctrl+click works without this; a click on the image above as well)"));
  where_ = new QLabel(tr("<span style='color:#78aaff'>value</span> · <span style='color:#ff963c'>opacity</span>"
                         " · accumulated alpha · colour strip"), this);
  where_->setObjectName("probeWhere");
  where_->setWordWrap(true); // the legend wraps in a narrow dock instead of widening it
  row->addWidget(toggle_);
  row->addWidget(where_, 1);
  v->addLayout(row);
  for (int i = 0; i < 2; ++i) {
    plots_[i] = new ProbePlot(this);
    plots_[i]->setObjectName(i == 0 ? "probePlotLeft" : "probePlotRight");
    v->addWidget(plots_[i]);
  }
  toggle_->setChecked(QSettings().value("comparison/probe", false).toBool());
  connect(toggle_, &QPushButton::toggled, this, [](bool on) { QSettings().setValue("comparison/probe", on); });
  view_->viewport()->installEventFilter(this);
}

RayProbePanel::~RayProbePanel() = default;

void RayProbePanel::setProbing(bool on) { toggle_->setChecked(on); }
bool RayProbePanel::probing() const { return toggle_->isChecked(); }

void RayProbePanel::probe(int x, int y) {
  ComparisonScene& scene = view_->scene();
  for (Side side : {Side::Left, Side::Right}) {
    const ProbeResult r = probeSide(scene, side, x, y);
    plots_[static_cast<int>(side)]->setResult(
        tr("%1 (%2) at pixel %3, %4").arg(side == Side::Left ? tr("Left") : tr("Right"),
                                         QString::fromStdString(scene.mapperId(side))).arg(x).arg(y), r);
  }
  emit probed(x, y);
}

bool RayProbePanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_->viewport()) return false;
  if (event->type() != QEvent::MouseButtonPress && event->type() != QEvent::MouseButtonRelease) return false;
  auto* e = static_cast<QMouseEvent*>(event);
  const bool wanted = e->button() == Qt::LeftButton && (probing() || (e->modifiers() & Qt::ControlModifier));
  if (!wanted) return false;
  const QPoint at = e->position().toPoint();
  if (event->type() == QEvent::MouseButtonPress) {
    pressAt_ = at;
    pressed_ = true;
    return probing(); // with Probe on the click is ours; Ctrl+drag still spins the camera
  }
  const bool click = pressed_ && (at - pressAt_).manhattanLength() <= kClickSlopPx;
  pressed_ = false;
  if (!click) return false;
  VtkViewport* vp = view_->viewport();
  const double dpr = vp->devicePixelRatioF();
  const int x = static_cast<int>(at.x() * dpr);
  const int y = static_cast<int>((vp->height() - 1 - at.y()) * dpr);
  Side side = Side::Left;
  int lx = 0, ly = 0;
  if (sideAtDisplayPixel(view_->scene(), x, y, side, lx, ly)) probe(lx, ly);
  return probing();
}

} // namespace voxlab
