#include "ViewOverlays.h"

#include "ComparisonView.h"
#include "Document.h"
#include "VoxelReadout.h"
#include "VtkViewport.h"
#include "WindowLevel.h"

#include <QAction>
#include <QEvent>
#include <QMainWindow>
#include <QMenu>
#include <QRect>
#include <QSettings>
#include <QToolBar>

#include <vtkAnnotatedCubeActor.h>
#include <vtkDiscretizableColorTransferFunction.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPiecewiseFunction.h>
#include <vtkProperty.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace voxlab {
namespace {
constexpr int kLegendWidthPx = 78;     // bar and labels
constexpr int kLegendMaxHeightPx = 280;
constexpr int kLegendGapPx = 14;       // between the legend and the marker below it
const char* const kMarkerKey = "view/orientationMarker";
const char* const kLegendKey = "view/colorLegend";
bool gShownByDefault = true;

void styleText(vtkTextProperty* p, int size) {
  p->SetFontSize(size);
  p->SetColor(0.88, 0.88, 0.88);
  p->SetBold(0);
  p->SetItalic(0);
  p->SetShadow(1);
}

// Face letters by axis: R/L red, A/P green, S/I yellow.
void styleFace(vtkProperty* p, double r, double g, double b) {
  p->SetColor(r, g, b);
  p->SetAmbient(1.0); // the letters read the same from every side
  p->SetDiffuse(0.0);
}
} // namespace

void ViewOverlays::setShownByDefault(bool shown) { gShownByDefault = shown; }
bool ViewOverlays::shownByDefault() { return gShownByDefault; }

ViewOverlays::ViewOverlays(Document* document, ComparisonView* view, bool persist, QObject* parent)
    : QObject(parent), document_(document), view_(view), persist_(persist) {
  QSettings settings;
  markerShown_ = settings.value(kMarkerKey, gShownByDefault).toBool();
  legendShown_ = settings.value(kLegendKey, gShownByDefault).toBool();
  for (int i = 0; i < 2; ++i) {
    SideOverlay& s = sides_[i];
    s.cube = vtkSmartPointer<vtkAnnotatedCubeActor>::New();
    s.cube->SetFaceTextScale(0.6);
    s.cube->SetTextEdgesVisibility(0);
    s.cube->SetCubeVisibility(1);
    s.cube->GetCubeProperty()->SetColor(0.62, 0.64, 0.68);
    styleFace(s.cube->GetXPlusFaceProperty(), 0.95, 0.35, 0.35);
    styleFace(s.cube->GetXMinusFaceProperty(), 0.95, 0.35, 0.35);
    styleFace(s.cube->GetYPlusFaceProperty(), 0.35, 0.9, 0.35);
    styleFace(s.cube->GetYMinusFaceProperty(), 0.35, 0.9, 0.35);
    styleFace(s.cube->GetZPlusFaceProperty(), 0.95, 0.9, 0.3);
    styleFace(s.cube->GetZMinusFaceProperty(), 0.95, 0.9, 0.3);
    s.marker = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
    s.marker->SetOrientationMarker(s.cube);
    s.marker->SetInteractor(view_->viewport()->interactor());
    s.marker->SetOutlineColor(0.5, 0.5, 0.5);

    s.colors = vtkSmartPointer<vtkDiscretizableColorTransferFunction>::New();
    s.opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
    s.legend = vtkSmartPointer<vtkScalarBarActor>::New();
    s.legend->SetLookupTable(s.colors);
    s.legend->SetUseOpacity(1); // the opacity as a checkerboard showing through the colours
    s.legend->SetOrientationToVertical();
    s.legend->SetNumberOfLabels(5); // the range's ends and three between
    s.legend->SetLabelFormat("%.5g");
    s.legend->SetMaximumNumberOfColors(128);
    s.legend->UnconstrainedFontSizeOn();
    s.legend->SetBarRatio(0.28);
    s.legend->SetTextPositionToPrecedeScalarBar(); // labels inside, the bar at the view's edge
    styleText(s.legend->GetLabelTextProperty(), 12);
    styleText(s.legend->GetTitleTextProperty(), 12);
    s.legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    s.legend->SetVisibility(legendShown_);
    s.overlay = vtkSmartPointer<vtkRenderer>::New();
    s.overlay->SetLayer(1);
    s.overlay->InteractiveOff(); // the mouse finds the side's renderer below it
    s.overlay->AddActor2D(s.legend);
  }
  view_->viewport()->installEventFilter(this);
  connect(document_, &Document::volumeChanged, this, [this] {
    updateLabels();
    updateLegends();
  });
  connect(document_, &Document::propertyChanged, this, &ViewOverlays::updateLegends);
  connect(view_, &ComparisonView::layoutChanged, this, [this] { place(); });
  updateLabels();
  updateLegends();
  place();
}

ViewOverlays::~ViewOverlays() {
  for (SideOverlay& s : sides_) {
    if (s.marker->GetEnabled()) s.marker->SetEnabled(0);
    s.marker->SetInteractor(nullptr);
  }
}

bool ViewOverlays::sideShown(Side side) const {
  return side == Side::Left || view_->layout() == ViewLayout::SideBySide;
}

void ViewOverlays::updateLabels() {
  // The cube stands for the volume's box: turned as the direction matrix turns the index axes
  // into world space, each face named by the patient direction its normal points to.
  const SliceGeometry g = sliceGeometryOf(document_->hasVolume() ? document_->volume().image.Get() : nullptr);
  std::array<Vec3, 3> axis{};
  for (int c = 0; c < 3; ++c) {
    const Vec3 d = g.indexToWorld(Vec3{c == 0 ? 1.0 : 0.0, c == 1 ? 1.0 : 0.0, c == 2 ? 1.0 : 0.0});
    const Vec3 o = g.indexToWorld(Vec3{0, 0, 0});
    Vec3 v{d[0] - o[0], d[1] - o[1], d[2] - o[2]};
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (double& x : v) x = n > 0 ? x / n : 0.0;
    axis[static_cast<std::size_t>(c)] = v;
  }
  auto neg = [](const Vec3& v) { return Vec3{-v[0], -v[1], -v[2]}; };
  vtkNew<vtkMatrix4x4> turn;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) turn->SetElement(r, c, axis[static_cast<std::size_t>(c)][static_cast<std::size_t>(r)]);
  for (SideOverlay& s : sides_) {
    s.cube->SetXPlusFaceText(orientationLetters(axis[0]).c_str());
    s.cube->SetXMinusFaceText(orientationLetters(neg(axis[0])).c_str());
    s.cube->SetYPlusFaceText(orientationLetters(axis[1]).c_str());
    s.cube->SetYMinusFaceText(orientationLetters(neg(axis[1])).c_str());
    s.cube->SetZPlusFaceText(orientationLetters(axis[2]).c_str());
    s.cube->SetZMinusFaceText(orientationLetters(neg(axis[2])).c_str());
    s.cube->SetUserMatrix(turn);
  }
  view_->render();
}

void ViewOverlays::updateLegends() {
  const Session& session = document_->session();
  const bool ct = document_->hasVolume() && isCtLike(document_->volume().info);
  for (int i = 0; i < 2; ++i) {
    SideOverlay& s = sides_[i];
    const TransferFunction& tf = session.tf(session.sides[static_cast<std::size_t>(i)].frontTransfer);
    tf.toVtk(s.colors, s.opacity);
    // The bar spans the function's whole range, its ends held flat as VTK clamps beyond the points.
    double rgb[3];
    for (double x : {tf.lo(), tf.hi()}) {
      s.colors->GetColor(x, rgb);
      s.colors->AddRGBPoint(x, rgb[0], rgb[1], rgb[2]);
      s.opacity->AddPoint(x, s.opacity->GetValue(x));
    }
    s.colors->SetScalarOpacityFunction(s.opacity);
    s.colors->EnableOpacityMappingOn();
    s.colors->Build();
    s.legend->SetTitle(ct ? "HU" : "value");
  }
  // propertyChanged renders the view already.
}

ViewOverlays::Placement ViewOverlays::placement() const {
  VtkViewport* vp = view_->viewport();
  const double dpr = vp->devicePixelRatioF();
  Placement p;
  p.width = std::max(1.0, std::round(vp->width() * dpr));
  p.height = std::max(1.0, std::round(vp->height() * dpr));
  // The left renderer ends at half the width; the right one takes the rest.
  p.sideWidth = view_->layout() == ViewLayout::SideBySide ? std::round(0.5 * p.width) : p.width;
  p.marker = std::floor(std::min<double>(kMarkerPx * dpr, 0.3 * std::min(p.sideWidth, p.height)));
  p.margin = std::round(kMarginPx * dpr);
  p.legendWidth = std::round(kLegendWidthPx * dpr);
  p.legendBottom = p.margin + p.marker + std::round(kLegendGapPx * dpr);
  p.legendHeight = std::floor(std::min(kLegendMaxHeightPx * dpr, p.height - p.legendBottom - 2 * p.margin));
  return p;
}

void ViewOverlays::place() {
  const Placement p = placement();
  const double dpr = view_->viewport()->devicePixelRatioF();
  for (int i = 0; i < 2; ++i) {
    SideOverlay& s = sides_[i];
    const Side side = static_cast<Side>(i);
    // Lower right of the side: (xmin, ymin, xmax, ymax) as fractions of the side's renderer.
    const double x1 = 1.0 - p.margin / p.sideWidth, x0 = x1 - p.marker / p.sideWidth;
    const double y0 = p.margin / p.height, y1 = y0 + p.marker / p.height;
    if (s.marker->GetEnabled()) s.marker->SetEnabled(0);
    s.marker->SetViewport(x0, y0, x1, y1);
    if (markerShown_ && sideShown(side)) {
      s.marker->SetCurrentRenderer(view_->scene().renderer(side));
      s.marker->SetEnabled(1);
      s.marker->InteractiveOff(); // a marker, not a handle: the mouse keeps turning the camera
    }
    // The legend's renderer covers the side (it goes with the side in the single view).
    vtkRenderWindow* window = view_->viewport()->renderWindow();
    if (sideShown(side)) {
      s.overlay->SetViewport(view_->scene().renderer(side)->GetViewport());
      if (!window->HasRenderer(s.overlay)) window->AddRenderer(s.overlay);
      if (window->GetNumberOfLayers() < 2) window->SetNumberOfLayers(2);
    } else if (window->HasRenderer(s.overlay)) {
      window->RemoveRenderer(s.overlay);
    }
    // The legend above the marker, along the right edge (normalized coordinates of the side).
    s.legend->SetPosition(1.0 - (p.legendWidth + p.margin) / p.sideWidth, p.legendBottom / p.height);
    s.legend->SetWidth(p.legendWidth / p.sideWidth);
    s.legend->SetHeight(std::max(0.0, p.legendHeight) / p.height);
    s.legend->SetVisibility(legendShown_ && p.legendHeight > 40 * dpr);
  }
  view_->render();
}

bool ViewOverlays::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_->viewport() && event->type() == QEvent::Resize) place();
  return QObject::eventFilter(watched, event);
}

void ViewOverlays::setMarkerShown(bool shown) {
  if (shown == markerShown_) return;
  markerShown_ = shown;
  if (persist_) QSettings().setValue(kMarkerKey, shown);
  place();
}

void ViewOverlays::setLegendShown(bool shown) {
  if (shown == legendShown_) return;
  legendShown_ = shown;
  if (persist_) QSettings().setValue(kLegendKey, shown);
  place();
}

void ViewOverlays::addActions(QMenu* viewMenu, QMainWindow* window) {
  QAction* marker = viewMenu->addAction(tr("&Orientation Marker"), QKeySequence(tr("O")), this,
                                        [this](bool on) { setMarkerShown(on); });
  marker->setCheckable(true);
  marker->setChecked(markerShown_);
  marker->setObjectName("actionOrientationMarker");
  marker->setIconText(tr("Cube"));
  marker->setToolTip(tr("Orientation marker: a cube labelled R/L, A/P, S/I in each 3D view (O)"));
  QAction* legend = viewMenu->addAction(tr("&Colour Legend"), QKeySequence(tr("C")), this,
                                        [this](bool on) { setLegendShown(on); });
  legend->setCheckable(true);
  legend->setChecked(legendShown_);
  legend->setObjectName("actionColorLegend");
  legend->setIconText(tr("Legend"));
  legend->setToolTip(tr("Colour legend: the transfer function's colours and opacity over its value range (C)"));

  // The standard views where a user sees them: one letter each, the menu's actions themselves.
  toolBar_ = window->addToolBar(tr("Views"));
  toolBar_->setObjectName("viewsToolBar");
  toolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  struct Button {
    const char* name;
    const char* letter;
  };
  static const Button kButtons[] = {{"Anterior", "A"}, {"Posterior", "P"}, {"Left", "L"},
                                    {"Right", "R"},    {"Superior", "S"},  {"Inferior", "I"}};
  for (const Button& b : kButtons) {
    QAction* a = window->findChild<QAction*>(QStringLiteral("actionView") + QLatin1String(b.name));
    if (!a) continue;
    a->setIconText(QLatin1String(b.letter));
    a->setToolTip(tr("View from the %1 (%2)").arg(QString::fromLatin1(b.name).toLower(), a->shortcut().toString(QKeySequence::NativeText)));
    toolBar_->addAction(a);
  }
  toolBar_->addSeparator();
  toolBar_->addAction(marker);
  toolBar_->addAction(legend);
}

vtkScalarBarActor* ViewOverlays::legend(Side side) const { return sides_[static_cast<int>(side)].legend; }
vtkAnnotatedCubeActor* ViewOverlays::cube(Side side) const { return sides_[static_cast<int>(side)].cube; }
vtkOrientationMarkerWidget* ViewOverlays::marker(Side side) const { return sides_[static_cast<int>(side)].marker; }

QRect ViewOverlays::markerRect(Side side) const {
  const Placement p = placement();
  const double x0 = side == Side::Right ? p.width - p.sideWidth : 0.0;
  return QRect(static_cast<int>(x0 + p.sideWidth - p.margin - p.marker), static_cast<int>(p.height - p.margin - p.marker),
               static_cast<int>(p.marker), static_cast<int>(p.marker));
}

QRect ViewOverlays::legendRect(Side side) const {
  const Placement p = placement();
  const double x0 = side == Side::Right ? p.width - p.sideWidth : 0.0;
  return QRect(static_cast<int>(x0 + p.sideWidth - p.margin - p.legendWidth),
               static_cast<int>(p.height - p.legendBottom - p.legendHeight), static_cast<int>(p.legendWidth),
               static_cast<int>(std::max(0.0, p.legendHeight)));
}

} // namespace voxlab
