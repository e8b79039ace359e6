#pragma once
// Geometry of the axial, coronal and sagittal slice views, without Qt or VTK: index <-> world
// through the volume's spacing, origin and direction matrix, which index axis each view slices
// and how it lies on the screen, the orientation letters at its edges, and the pixel <-> world
// mapping of a view that shows a whole slice.
//
// Convention: world coordinates are RAS, +x towards the patient's right, +y anterior, +z
// superior (VTK's and 3D Slicer's convention, and the one ComparisonScene's Anterior camera
// assumes). Column c of the direction matrix is the world direction of index axis c, as in
// vtkImageData::GetDirectionMatrix; the identity (every loader's default) therefore means i runs
// to the patient's right, j to the front, k up. The views follow the radiological convention:
// axial seen from the feet (patient's right on the screen's left, anterior at the top), coronal
// seen from the front (right on the left, superior at the top), sagittal seen from the patient's
// left (anterior on the left, superior at the top).
#include <array>
#include <string>

namespace voxlab {

using Vec3 = std::array<double, 3>;
using Index3 = std::array<int, 3>;

enum class SliceOrientation { Axial = 0, Coronal = 1, Sagittal = 2 };
constexpr std::array<SliceOrientation, 3> kSliceOrientations{SliceOrientation::Axial, SliceOrientation::Coronal,
                                                             SliceOrientation::Sagittal};
const char* sliceOrientationName(SliceOrientation o); // "axial", "coronal", "sagittal"

// How one view lies: which index axis it slices (the wheel steps it) and which index axes run
// along the screen. right, up and viewDirection are world unit vectors; viewDirection points from
// the camera into the screen (up x right).
struct SliceFrame {
  int sliceAxis = 2;
  int rightAxis = 0, upAxis = 1;
  int rightSign = 1, upSign = 1; // +1: moving right (up) on the screen increases the index
  Vec3 right{1, 0, 0}, up{0, 1, 0}, viewDirection{0, 0, 1};
};

struct EdgeLabels {
  std::string left, right, top, bottom;
};

// Letters of the patient directions a world direction points to (R/L, A/P, S/I), the largest
// component first; a component counts when it is at least kObliqueShare of the unit vector, so
// an axis-aligned direction gives one letter and a 45-degree one two ("LA"). Empty for a zero
// vector.
constexpr double kObliqueShare = 0.25;
std::string orientationLetters(const Vec3& worldDirection);

class SliceGeometry {
public:
  SliceGeometry(); // one voxel at the origin
  // direction: row-major 3x3, column c = world direction of index axis c. A singular or
  // non-finite matrix is replaced by the identity (directionValid() says so).
  SliceGeometry(const Index3& dims, const Vec3& spacing, const Vec3& origin,
                const std::array<double, 9>& direction = {1, 0, 0, 0, 1, 0, 0, 0, 1});

  const Index3& dims() const { return dims_; }
  const Vec3& spacing() const { return spacing_; }
  bool directionValid() const { return directionValid_; }

  Vec3 indexToWorld(const Vec3& ijk) const; // origin + D * (ijk .* spacing), continuous
  Vec3 indexToWorld(const Index3& ijk) const;
  Vec3 worldToIndex(const Vec3& xyz) const; // the inverse, continuous
  Index3 clamp(const Index3& ijk) const;    // into [0, dims - 1]
  Index3 nearestVoxel(const Vec3& xyz) const; // rounded and clamped
  bool inside(const Vec3& xyz) const; // within the voxels' cells (half a voxel beyond the centres)

  // The index axis that runs closest to world axis `worldAxis` (0 = x, 1 = y, 2 = z); the three
  // form a permutation (the largest |D| entry is paired first).
  int indexAxisAlong(int worldAxis) const { return axisOfWorld_[static_cast<std::size_t>(worldAxis)]; }
  SliceFrame frame(SliceOrientation o) const;
  EdgeLabels edgeLabels(SliceOrientation o) const;
  // Length in world units of the volume along an index axis, whole voxels (dims * spacing).
  double extent(int indexAxis) const;
  // The point the view centres on: the volume's centre moved onto the slice through `cursor`.
  Vec3 sliceCentre(SliceOrientation o, const Index3& cursor) const;
  // The slice that steps with the wheel, clamped: cursor with its slice axis moved by `steps`.
  Index3 stepSlice(SliceOrientation o, const Index3& cursor, int steps) const;

private:
  Index3 dims_{1, 1, 1};
  Vec3 spacing_{1, 1, 1};
  Vec3 origin_{0, 0, 0};
  std::array<double, 9> d_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 9> inverse_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<int, 3> axisOfWorld_{0, 1, 2};
  bool directionValid_ = true;
};

// A parallel view of one whole slice: `centre` in the middle of a width x height pixel view,
// `worldPerPixel` world units per pixel in both directions. Pixel (x, y) counts from the top left
// (Qt's widget coordinates); positions are of pixel centres, as VTK's parallel projection draws.
struct SliceScreen {
  Vec3 centre{0, 0, 0};
  Vec3 right{1, 0, 0}, up{0, 1, 0};
  double worldPerPixel = 1.0;
  int width = 1, height = 1;

  Vec3 worldAt(double x, double y) const;
  std::array<double, 2> pixelOf(const Vec3& world) const; // the inverse, on the view's plane
  double parallelScale() const { return 0.5 * height * worldPerPixel; } // vtkCamera's
};

// The slice fits the view with `margin` (1.0: touching the nearer edges) to spare.
constexpr double kSliceFitMargin = 1.05;
SliceScreen fitSlice(const SliceGeometry& g, SliceOrientation o, const Index3& cursor, int width, int height,
                     double margin = kSliceFitMargin);

} // namespace voxlab
