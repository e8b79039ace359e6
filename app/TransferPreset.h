#pragma once
// Transfer-function presets: colour, opacity (and optional gradient opacity) control points plus
// shading, and optionally the technique (mode and quality), stored as JSON. Built-ins ship in
// data/presets and are compiled in as Qt resources; user presets live in the app data folder.
#include <QJsonObject>
#include <QString>

#include <optional>
#include <string>
#include <vector>

#include "core/RenderParams.h"

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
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
  double ambient = core::kDefaultAmbient, diffuse = core::kDefaultDiffuse, specular = core::kDefaultSpecular,
         specularPower = core::kDefaultSpecularPower;
  bool linearInterpolation = true;
  // The technique the preset carries ("technique" in JSON); empty: the view keeps its own.
  std::optional<core::RenderMode> mode;
  double stepVoxels = 0.0; // sample step in voxels (smallest spacing); 0: the mapper's default
  std::optional<bool> interactive; // coarser frames while the camera moves
};

// The most points one list of a preset (colour, opacity, gradient opacity) may hold; a preset,
// user preset file or session holding more is refused before any point is built.
constexpr std::size_t kMaxPresetPoints = 100000;

// Parses one preset; returns false with a reason (naming the bad member) in `error`.
bool parsePreset(const QByteArray& json, TransferPreset& preset, QString& error);

bool parsePresetObject(const QJsonObject& object, TransferPreset& preset, QString& error);
// The JSON object parsePresetObject reads back to an equal preset.
QJsonObject presetToJson(const TransferPreset& preset);

// The built-in presets in a fixed order.
const std::vector<TransferPreset>& builtinPresets();
const TransferPreset* findPreset(const std::string& id);
std::string presetIdList();

// User presets: one JSON file per preset in QStandardPaths::AppDataLocation/presets.
QString userPresetDir();
std::vector<TransferPreset> userPresets(); // sorted by name; unreadable files are skipped
// Writes <dir>/<id>.json atomically; refuses ids of built-ins and ids that are not file names.
bool saveUserPreset(const TransferPreset& preset, QString& error);
// A built-in or a user preset by id.
std::optional<TransferPreset> lookupPreset(const std::string& id);

// The preset a freshly loaded volume gets: by modality, then by value range (CT-like data has
// air near -1000), else the course's grey ramp.
const TransferPreset& defaultPresetFor(const std::string& modality, double minValue);

// Filling VTK's functions in one pass. VTK 9.1's AddPoint / AddRGBPoint sort every node after
// each insertion, so n points cost n sorts (30 000 took 16 s, a million never ends). Points are
// taken sorted by x (sorted here when they are not; of equal x the last wins, as with AddPoint).
// Opacity: all points exactly, through FillFromDataPointer (one sort). Colour: VTK has no
// one-pass fill for arbitrary positions, so up to kExactVtkColorNodes points go in exactly
// (measured here: 11 ms for 1024, 350 ms for 4096), more are sampled at kVtkColorTableNodes even
// positions in one pass (BuildFunctionFromTable).
constexpr std::size_t kExactVtkColorNodes = 1024;
constexpr std::size_t kVtkColorTableNodes = 4096;
void fillVtkOpacity(vtkPiecewiseFunction* f, std::vector<OpacityPoint> points);
void fillVtkColor(vtkColorTransferFunction* f, std::vector<ColorPoint> points);

// Writes the preset into the property (colour, scalar opacity, gradient opacity, shading,
// interpolation). Relative points are mapped onto [minValue, maxValue].
void applyPreset(const TransferPreset& preset, double minValue, double maxValue,
                 vtkVolumeProperty* property);

} // namespace voxlab
