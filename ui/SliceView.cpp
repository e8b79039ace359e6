#include "SliceView.h"

#include "SliceColors.h"
#include "SliceCursor.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCornerAnnotation.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageSlice.h>
#include <vtkImageSliceMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace voxlab {
namespace {
constexpr int kWheelStep = 120; // QWheelEvent angle delta of one notch
// The crosshair floats this many slice spacings towards the camera, so the slice never hides it.
constexpr double kCrosshairLift = 0.5;
constexpr int kMaxFontSize = 14;

const char* title(SliceOrientation o) {
  switch (o) {
  case SliceOrientation::Axial: return "Axial";
  case SliceOrientation::Coronal: return "Coronal";
  case SliceOrientation::Sagittal: return "Sagittal";
  }
  return "";
}

const char* axisName(int axis) { return axis == 0 ? "i" : axis == 1 ? "j" : "k"; }
} // namespace

SliceView::SliceView(SliceOrientation orientation, SliceCursor* cursor, QWidget* parent)
    : VtkViewport(parent), orientation_(orientation), cursor_(cursor) {
  setObjectName(QString::fromLatin1(sliceOrientationName(orientation)) + "View");
  setMouseTracking(true); // the readout follows the mouse
  setMinimumSize(96, 96);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0, 0, 0);
  renderer_->GetActiveCamera()->ParallelProjectionOn();
  renderWindow()->AddRenderer(renderer_);

  mapper_ = vtkSmartPointer<vtkImageSliceMapper>::New();
  mapper_->BorderOn(); // whole voxels at the edges, so a click maps to the voxel drawn under it
  slice_ = vtkSmartPointer<vtkImageSlice>::New();
  slice_->SetMapper(mapper_);
  slice_->GetProperty()->SetInterpolationTypeToNearest(); // one voxel, one value, as the readout
  slice_->VisibilityOff();
  renderer_->AddViewProp(slice_);

  // Two lines through the crosshair, each in the colour of the view whose slice it is.
  crosshairPoints_ = vtkSmartPointer<vtkPoints>::New();
  crosshairPoints_->SetNumberOfPoints(4);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType l = 0; l < 2; ++l) {
    const vtkIdType ends[2] = {2 * l, 2 * l + 1};
    lines->InsertNextCell(2, ends);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(crosshairPoints_);
  poly->SetLines(lines);
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(2);
  poly->GetCellData()->SetScalars(colors);
  auto lineMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  lineMapper->SetInputData(poly);
  crosshair_ = vtkSmartPointer<vtkActor>::New();
  crosshair_->SetMapper(lineMapper);
  crosshair_->GetProperty()->SetLineWidth(1.0);
  crosshair_->GetProperty()->LightingOff();
  crosshair_->VisibilityOff();
  renderer_->AddActor(crosshair_);

  text_ = vtkSmartPointer<vtkCornerAnnotation>::New();
  text_->SetMaximumFontSize(kMaxFontSize);
  text_->SetLinearFontScaleFactor(2);
  text_->SetNonlinearFontScaleFactor(1);
  const auto c = sliceColor(orientation);
  text_->GetTextProperty()->SetColor(c[0], c[1], c[2]);
  renderer_->AddViewProp(text_);

  connect(cursor_, &SliceCursor::volumeChanged, this, &SliceView::onVolumeChanged);
  connect(cursor_, &SliceCursor::voxelChanged, this, &SliceView::onVoxelChanged);
  connect(cursor_, &SliceCursor::windowChanged, this, &SliceView::onWindowChanged);
  if (cursor_->hasVolume()) onVolumeChanged();
}

SliceView::~SliceView() = default;

vtkCamera* SliceView::camera() const { return renderer_->GetActiveCamera(); }

SliceScreen SliceView::screen() const {
  return fitSlice(cursor_->geometry(), orientation_, cursor_->voxel(), width(), height());
}

int SliceView::sliceIndex() const {
  return cursor_->voxel()[static_cast<std::size_t>(cursor_->geometry().frame(orientation_).sliceAxis)];
}

QString SliceView::annotation(int position) const {
  const char* t = text_->GetText(position);
  return t ? QString::fromUtf8(t) : QString();
}

int SliceView::shownSlice() const { return mapper_->GetSliceNumber(); }

WindowLevel SliceView::shownWindow() const {
  return {slice_->GetProperty()->GetColorWindow(), slice_->GetProperty()->GetColorLevel()};
}

Vec3 SliceView::crosshairCentre() const {
  // Read back from the lines drawn: the vertical line's offset along screen right, the
  // horizontal one's along screen up, on the slice plane.
  const SliceFrame f = cursor_->geometry().frame(orientation_);
  const Vec3 c = cursor_->geometry().sliceCentre(orientation_, cursor_->voxel());
  double horizontal[3], vertical[3];
  crosshairPoints_->GetPoint(0, horizontal);
  crosshairPoints_->GetPoint(2, vertical);
  double u = 0, v = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    u += (vertical[a] - c[a]) * f.right[a];
    v += (horizontal[a] - c[a]) * f.up[a];
  }
  return {c[0] + u * f.right[0] + v * f.up[0], c[1] + u * f.right[1] + v * f.up[1], c[2] + u * f.right[2] + v * f.up[2]};
}

void SliceView::onVolumeChanged() {
  vtkImageData* image = cursor_->image();
  slice_->SetVisibility(image != nullptr);
  crosshair_->SetVisibility(image != nullptr);
  if (!image) return;
  mapper_->SetInputData(image);
  mapper_->SetOrientation(cursor_->geometry().frame(orientation_).sliceAxis);
  // The letters at the edges, from the data's direction (SliceGeometry's RAS convention).
  const EdgeLabels e = cursor_->geometry().edgeLabels(orientation_);
  text_->SetText(vtkCornerAnnotation::LeftEdge, e.left.c_str());
  text_->SetText(vtkCornerAnnotation::RightEdge, e.right.c_str());
  // The top and bottom letters one line in from the edge, clear of the corner texts of a narrow view.
  text_->SetText(vtkCornerAnnotation::UpperEdge, ("\n" + e.top).c_str());
  text_->SetText(vtkCornerAnnotation::LowerEdge, (e.bottom + "\n").c_str());
  onWindowChanged();
  onVoxelChanged();
}

void SliceView::onVoxelChanged() {
  if (!cursor_->hasVolume()) return;
  int extent[6];
  cursor_->image()->GetExtent(extent);
  const int axis = cursor_->geometry().frame(orientation_).sliceAxis;
  mapper_->SetSliceNumber(extent[2 * axis] + sliceIndex());
  placeCamera();
  updateCrosshair();
  updateText();
  requestRender();
}

void SliceView::onWindowChanged() {
  const WindowLevel& w = cursor_->window();
  slice_->GetProperty()->SetColorWindow(w.width);
  slice_->GetProperty()->SetColorLevel(w.level);
  updateText();
  requestRender();
}

void SliceView::placeCamera() {
  const SliceScreen s = screen();
  const SliceFrame f = cursor_->geometry().frame(orientation_);
  const double distance = 4.0 * (s.worldPerPixel * (s.width + s.height) + 1.0);
  vtkCamera* cam = camera();
  cam->SetFocalPoint(s.centre.data());
  cam->SetPosition(s.centre[0] - distance * f.viewDirection[0], s.centre[1] - distance * f.viewDirection[1],
                   s.centre[2] - distance * f.viewDirection[2]);
  cam->SetViewUp(f.up.data());
  cam->SetParallelScale(s.parallelScale());
  cam->SetClippingRange(0.5 * distance, 1.5 * distance);
}

void SliceView::updateCrosshair() {
  const SliceGeometry& g = cursor_->geometry();
  const SliceFrame f = g.frame(orientation_);
  const Vec3 p = g.indexToWorld(cursor_->voxel());
  const double lift = kCrosshairLift * std::abs(g.spacing()[static_cast<std::size_t>(f.sliceAxis)]);
  const double halfRight = 0.5 * g.extent(f.rightAxis), halfUp = 0.5 * g.extent(f.upAxis);
  const Vec3 centre = g.sliceCentre(orientation_, cursor_->voxel());
  // Offsets of the crosshair from the slice centre along the screen axes.
  double u = 0, v = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    u += (p[a] - centre[a]) * f.right[a];
    v += (p[a] - centre[a]) * f.up[a];
  }
  auto point = [&](int id, double alongRight, double alongUp) {
    double q[3];
    for (std::size_t a = 0; a < 3; ++a) {
      q[a] = centre[a] + alongRight * f.right[a] + alongUp * f.up[a] - lift * f.viewDirection[a];
    }
    crosshairPoints_->SetPoint(id, q);
  };
  point(0, -halfRight, v); // the horizontal line: the slice of the view normal to the up axis
  point(1, halfRight, v);
  point(2, u, -halfUp); // the vertical line: the slice of the view normal to the right axis
  point(3, u, halfUp);
  crosshairPoints_->Modified();
  auto* colors = vtkUnsignedCharArray::SafeDownCast(
      vtkPolyData::SafeDownCast(crosshair_->GetMapper()->GetInput())->GetCellData()->GetScalars());
  const SliceOrientation across[2] = {orientationSlicing(g, f.upAxis), orientationSlicing(g, f.rightAxis)};
  for (int l = 0; l < 2; ++l) {
    const auto c = sliceColor(across[l]);
    colors->SetTuple3(l, 255 * c[0], 255 * c[1], 255 * c[2]);
  }
  colors->Modified();
}

void SliceView::updateText() {
  if (!cursor_->hasVolume()) return;
  const SliceGeometry& g = cursor_->geometry();
  const int axis = g.frame(orientation_).sliceAxis;
  const QString upper = QStringLiteral("%1  %2 %3 / %4")
                            .arg(QLatin1String(title(orientation_)), QLatin1String(axisName(axis)))
                            .arg(sliceIndex())
                            .arg(g.dims()[static_cast<std::size_t>(axis)] - 1);
  text_->SetText(vtkCornerAnnotation::UpperLeft, upper.toUtf8().constData());
  const WindowLevel& w = cursor_->window();
  const QString lower = QStringLiteral("W %1  L %2").arg(w.width, 0, 'g', 5).arg(w.level, 0, 'g', 5);
  text_->SetText(vtkCornerAnnotation::LowerLeft, lower.toUtf8().constData());
}

void SliceView::resizeGL(int w, int h) {
  VtkViewport::resizeGL(w, h);
  if (cursor_->hasVolume()) placeCamera();
}

Index3 SliceView::voxelAt(const QPointF& pos) const {
  const SliceScreen s = screen();
  Index3 v = cursor_->geometry().nearestVoxel(s.worldAt(std::floor(pos.x()), std::floor(pos.y())));
  const auto axis = static_cast<std::size_t>(cursor_->geometry().frame(orientation_).sliceAxis);
  v[axis] = cursor_->voxel()[axis]; // the shown slice, whatever rounding says
  return v;
}

void SliceView::moveCrosshairTo(const QPointF& pos) {
  if (cursor_->hasVolume()) cursor_->setVoxel(voxelAt(pos));
}

bool SliceView::event(QEvent* event) {
  // Page Up / Page Down step this view's slice even where a window shortcut would take them.
  if (event->type() == QEvent::ShortcutOverride) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() == Qt::Key_PageUp || key->key() == Qt::Key_PageDown) {
      event->accept();
      return true;
    }
  }
  return VtkViewport::event(event);
}

void SliceView::mousePressEvent(QMouseEvent* event) {
  setFocus(Qt::MouseFocusReason);
  if (event->button() == Qt::LeftButton) {
    movingCrosshair_ = true;
    moveCrosshairTo(event->position());
  } else if (event->button() == Qt::RightButton) {
    windowing_ = true;
    windowStart_ = event->position();
    windowAtStart_ = cursor_->window();
  }
  event->accept();
}

void SliceView::mouseMoveEvent(QMouseEvent* event) {
  if (movingCrosshair_) moveCrosshairTo(event->position());
  if (windowing_) { // until the release, which comes here too (the press grabbed the mouse)
    const QPointF d = event->position() - windowStart_;
    const VolumeInfo& info = cursor_->info();
    cursor_->setWindow(dragWindow(windowAtStart_, d.x(), -d.y(), info.range[0], info.range[1]));
  }
  if (cursor_->hasVolume()) emit hovered(cursor_->readout(voxelAt(event->position())));
  event->accept();
}

void SliceView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) movingCrosshair_ = false;
  if (event->button() == Qt::RightButton) windowing_ = false;
  event->accept();
}

void SliceView::mouseDoubleClickEvent(QMouseEvent* event) { mousePressEvent(event); }

void SliceView::wheelEvent(QWheelEvent* event) {
  wheelRemainder_ += event->angleDelta().y();
  const int steps = wheelRemainder_ / kWheelStep;
  wheelRemainder_ -= steps * kWheelStep;
  if (steps != 0 && cursor_->hasVolume()) {
    cursor_->stepSlice(orientation_, steps);
    emit hovered(cursor_->readout(voxelAt(event->position())));
  }
  event->accept();
}

void SliceView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_PageUp || event->key() == Qt::Key_PageDown) {
    cursor_->stepSlice(orientation_, event->key() == Qt::Key_PageUp ? 1 : -1);
    event->accept();
    return;
  }
  VtkViewport::keyPressEvent(event);
}

void SliceView::leaveEvent(QEvent* event) {
  VtkViewport::leaveEvent(event);
  emit hovered(QString());
}

} // namespace voxlab
