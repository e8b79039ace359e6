#pragma once
// Transfer-function presets: colour, opacity (and optional gradient opacity) control points plus
// shading, stored as JSON. Built-ins ship in data/presets and are compiled in as Qt resources.
#include <QString>

#include <string>
#include <vector>

class vtkVolumeProperty;

namespace voxlab {

struct ColorPoint {
  double x = 0, r = 0, g = 0, b = 0;
};
struct OpacityPoint {
  double x = 0, a = 0;
};

// Absolute positions are data values (e.g. Hounsfield units); relative ones are fractions of
// the loaded volume's value range, so one preset fits any scalar type.
enum class PresetRange { Absolute, Relative };

struct TransferPreset {
  std::string id;
  std::string name;
  std::string description;
  std::string modality; // "CT", "MR" or "" for any
  PresetRange range = PresetRange::Relative;
  std::vector<ColorPoint> color;
  std::vector<OpacityPoint> opacity;
  std::vector<OpacityPoint> gradientOpacity; // empty: no gradient-magnitude weighting
  bool shade = false;
  double ambient = 0.1, diffuse = 0.7, specular = 0.2, specularPower = 10.0;
  bool linearInterpolation = true;
};

// Parses one preset; returns false with a reason (naming the bad member) in `error`.
bool parsePreset(const QByteArray& json, TransferPreset& preset, QString& error);

// The built-in presets in a fixed order.
const std::vector<TransferPreset>& builtinPresets();
const TransferPreset* findPreset(const std::string& id);
std::string presetIdList();

// The preset a freshly loaded volume gets: by modality, then by value range (CT-like data has
// air near -1000), else the course's grey ramp.
const TransferPreset& defaultPresetFor(const std::string& modality, double minValue);

// Writes the preset into the property (colour, scalar opacity, gradient opacity, shading,
// interpolation). Relative points are mapped onto [minValue, maxValue].
void applyPreset(const TransferPreset& preset, double minValue, double maxValue,
                 vtkVolumeProperty* property);

} // namespace voxlab
