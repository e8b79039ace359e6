#pragma once
// The slice views' crosshair in the 3D views: three lines through the crosshair voxel along the
// volume's index axes, each in the colour of the slice view it is the normal of (SliceColors),
// one actor per side of the ComparisonScene.
#include <vtkActor.h>
#include <vtkSmartPointer.h>

#include "SliceGeometry.h"

class vtkPoints;

namespace voxlab {

class ComparisonScene;
class SliceCursor;

class Crosshair3D {
public:
  explicit Crosshair3D(ComparisonScene& scene);
  ~Crosshair3D();
  Crosshair3D(const Crosshair3D&) = delete;
  Crosshair3D& operator=(const Crosshair3D&) = delete;

  void update(const SliceCursor& cursor); // the lines through the cursor voxel, across the volume
  void setVisible(bool visible);
  bool visible() const { return visible_; }
  // Where the lines cross, in world coordinates, read back from the lines drawn.
  Vec3 centre() const;
  vtkActor* actor(int side) const { return actors_[side]; }

private:
  ComparisonScene& scene_;
  vtkSmartPointer<vtkPoints> points_;
  vtkSmartPointer<vtkActor> actors_[2];
  SliceGeometry geometry_;
  bool visible_ = false;
};

} // namespace voxlab
