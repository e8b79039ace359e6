#pragma once
// The editable 1D transfer function: colour and opacity control points in data values over the
// loaded volume's range. Every edit keeps the points sorted, positions inside the range and
// colours and opacities inside [0, 1], so a function built here is always valid for VTK.
#include <QJsonObject>
#include <QString>

#include <vector>

#include "TransferPreset.h"

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace voxlab {

class TransferFunction {
public:
  // The most points a function read from JSON may hold (per list); more is refused.
  static constexpr std::size_t kMaxPoints = kMaxPresetPoints;
  // Above kExactVtkColorNodes colour points VTK gets the function sampled at this many even
  // positions (VTK has no one-pass fill for arbitrary ones); opacities always go over exactly.
  static constexpr std::size_t kMaxVtkColorNodes = kVtkColorTableNodes;

  TransferFunction() = default;
  TransferFunction(double lo, double hi); // a grey ramp over [lo, hi]
  // The preset's points in data values; relative presets stretch over [lo, hi].
  static TransferFunction fromPreset(const TransferPreset& preset, double lo, double hi);
  static TransferFunction fromVtk(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity,
                                  double lo, double hi);

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  // Changes the range; points outside it are clamped into it.
  void setRange(double lo, double hi);

  const std::vector<ColorPoint>& color() const { return color_; }
  const std::vector<OpacityPoint>& opacity() const { return opacity_; }
  const std::vector<OpacityPoint>& gradientOpacity() const { return gradient_; }

  // The piecewise-linear function between the points (as VTK evaluates it, in RGB), for
  // drawing and for new points that should not change the function where they land.
  ColorPoint colorAt(double x) const;
  double opacityAt(double x) const;

  // Inserts a point in order (replacing one at the same position); returns its index.
  int insertColor(ColorPoint p);
  int insertOpacity(OpacityPoint p);
  // Moves point i, clamped between its neighbours so that the order never changes; returns
  // false for an index out of range.
  bool moveColor(int i, ColorPoint p);
  bool moveOpacity(int i, OpacityPoint p);
  // Removes point i; the last point of each function stays (an empty one would draw nothing).
  bool removeColor(int i);
  bool removeOpacity(int i);

  void toVtk(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity) const;
  // Colour, opacity and gradient opacity into the property (shading is the side's own).
  void applyTo(vtkVolumeProperty* property) const;

  // As an absolute-range preset; `technique` fields are left for the caller.
  TransferPreset toPreset(const std::string& id, const std::string& name) const;
  QJsonObject toJson() const; // the preset JSON format, absolute range
  // Reads the preset JSON format; on error `out` is left unchanged.
  static bool fromJson(const QJsonObject& json, double lo, double hi, TransferFunction& out,
                       QString& error);

  bool operator==(const TransferFunction& o) const;
  bool operator!=(const TransferFunction& o) const { return !(*this == o); }

private:
  double clampX(double x) const;
  double lo_ = 0.0, hi_ = 1.0;
  std::vector<ColorPoint> color_;
  std::vector<OpacityPoint> opacity_;
  std::vector<OpacityPoint> gradient_; // passed through from presets; not edited here
};

} // namespace voxlab
