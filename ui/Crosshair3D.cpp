#include "Crosshair3D.h"

#include "SliceColors.h"
#include "SliceCursor.h"
#include "vtk/ComparisonScene.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace voxlab {
namespace {
constexpr double kLineWidth = 2.0;
}

Crosshair3D::Crosshair3D(ComparisonScene& scene) : scene_(scene) {
  points_ = vtkSmartPointer<vtkPoints>::New();
  points_->SetNumberOfPoints(6);
  for (vtkIdType p = 0; p < 6; ++p) points_->SetPoint(p, 0, 0, 0);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType l = 0; l < 3; ++l) {
    const vtkIdType ends[2] = {2 * l, 2 * l + 1};
    lines->InsertNextCell(2, ends);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points_);
  poly->SetLines(lines);
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(3);
  poly->GetCellData()->SetScalars(colors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  for (int side = 0; side < 2; ++side) {
    actors_[side] = vtkSmartPointer<vtkActor>::New();
    actors_[side]->SetMapper(mapper);
    actors_[side]->GetProperty()->SetLineWidth(kLineWidth);
    actors_[side]->GetProperty()->LightingOff();
    actors_[side]->VisibilityOff();
    actors_[side]->PickableOff();
    scene_.renderer(static_cast<Side>(side))->AddActor(actors_[side]);
  }
}

Crosshair3D::~Crosshair3D() {
  for (int side = 0; side < 2; ++side) {
    scene_.renderer(static_cast<Side>(side))->RemoveActor(actors_[side]);
  }
}

void Crosshair3D::update(const SliceCursor& cursor) {
  geometry_ = cursor.geometry();
  const SliceGeometry& g = geometry_;
  const Index3 v = cursor.voxel();
  auto* poly = vtkPolyData::SafeDownCast(actors_[0]->GetMapper()->GetInput());
  auto* colors = vtkUnsignedCharArray::SafeDownCast(poly->GetCellData()->GetScalars());
  for (int axis = 0; axis < 3; ++axis) {
    // Along index axis `axis`, from the first voxel's outer face to the last one's.
    Vec3 a{static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])}, b = a;
    a[static_cast<std::size_t>(axis)] = -0.5;
    b[static_cast<std::size_t>(axis)] = g.dims()[static_cast<std::size_t>(axis)] - 0.5;
    points_->SetPoint(2 * axis, g.indexToWorld(a).data());
    points_->SetPoint(2 * axis + 1, g.indexToWorld(b).data());
    const auto c = sliceColor(orientationSlicing(g, axis));
    colors->SetTuple3(axis, 255 * c[0], 255 * c[1], 255 * c[2]);
  }
  points_->Modified();
  colors->Modified();
  poly->Modified();
}

Vec3 Crosshair3D::centre() const {
  // Line 0 runs along i through the crosshair's j and k, line 1 along j through its i.
  double alongI[3], alongJ[3];
  points_->GetPoint(0, alongI);
  points_->GetPoint(2, alongJ);
  const Vec3 a = geometry_.worldToIndex({alongI[0], alongI[1], alongI[2]});
  const Vec3 b = geometry_.worldToIndex({alongJ[0], alongJ[1], alongJ[2]});
  return geometry_.indexToWorld(Vec3{b[0], a[1], a[2]});
}

void Crosshair3D::setVisible(bool visible) {
  visible_ = visible;
  for (auto& a : actors_) a->SetVisibility(visible);
}

} // namespace voxlab
