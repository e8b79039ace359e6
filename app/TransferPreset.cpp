#include "TransferPreset.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include <algorithm>

// Resources of a static library must be initialised by name, outside any namespace.
static void initPresetResources() { Q_INIT_RESOURCE(presets); }

namespace voxlab {
namespace {

bool readPoints(const QJsonObject& o, const char* key, int width, bool required,
                std::vector<std::vector<double>>& out, QString& error) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined()) {
    if (required) {
      error = QString("missing \"%1\"").arg(key);
    }
    return !required;
  }
  if (!v.isArray() || v.toArray().isEmpty()) {
    error = QString("\"%1\" must be a non-empty array").arg(key);
    return false;
  }
  double previous = -1e300;
  for (const QJsonValue& p : v.toArray()) {
    const QJsonArray a = p.toArray();
    if (a.size() != width) {
      error = QString("each point of \"%1\" needs %2 numbers").arg(key).arg(width);
      return false;
    }
    std::vector<double> row;
    for (const QJsonValue& n : a) {
      if (!n.isDouble()) {
        error = QString("\"%1\" holds a value that is not a number").arg(key);
        return false;
      }
      row.push_back(n.toDouble());
    }
    if (row[0] <= previous) {
      error = QString("the positions in \"%1\" must increase").arg(key);
      return false;
    }
    for (std::size_t i = 1; i < row.size(); ++i) {
      if (row[i] < 0.0 || row[i] > 1.0) {
        error = QString("colour and opacity values in \"%1\" must be within 0..1").arg(key);
        return false;
      }
    }
    previous = row[0];
    out.push_back(std::move(row));
  }
  return true;
}

} // namespace

bool parsePreset(const QByteArray& json, TransferPreset& preset, QString& error) {
  QJsonParseError pe;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
  if (pe.error != QJsonParseError::NoError) {
    error = "invalid JSON: " + pe.errorString();
    return false;
  }
  if (!doc.isObject()) {
    error = "a preset must be a JSON object";
    return false;
  }
  const QJsonObject o = doc.object();
  TransferPreset p;
  p.id = o.value("id").toString().toStdString();
  p.name = o.value("name").toString().toStdString();
  if (p.id.empty() || p.name.empty()) {
    error = "a preset needs an \"id\" and a \"name\"";
    return false;
  }
  p.description = o.value("description").toString().toStdString();
  p.modality = o.value("modality").toString().toStdString();
  const QString range = o.value("range").toString("relative");
  if (range != "absolute" && range != "relative") {
    error = "\"range\" must be \"absolute\" or \"relative\"";
    return false;
  }
  p.range = range == "absolute" ? PresetRange::Absolute : PresetRange::Relative;
  std::vector<std::vector<double>> color, opacity, gradient;
  if (!readPoints(o, "color", 4, true, color, error) ||
      !readPoints(o, "opacity", 2, true, opacity, error) ||
      !readPoints(o, "gradientOpacity", 2, false, gradient, error)) {
    return false;
  }
  for (const auto& c : color) {
    p.color.push_back({c[0], c[1], c[2], c[3]});
  }
  for (const auto& a : opacity) {
    p.opacity.push_back({a[0], a[1]});
  }
  for (const auto& a : gradient) {
    p.gradientOpacity.push_back({a[0], a[1]});
  }
  const QJsonObject s = o.value("shading").toObject();
  p.shade = s.value("enabled").toBool(false);
  p.ambient = s.value("ambient").toDouble(p.ambient);
  p.diffuse = s.value("diffuse").toDouble(p.diffuse);
  p.specular = s.value("specular").toDouble(p.specular);
  p.specularPower = s.value("specularPower").toDouble(p.specularPower);
  const QString interp = o.value("interpolation").toString("linear");
  if (interp != "linear" && interp != "nearest") {
    error = "\"interpolation\" must be \"linear\" or \"nearest\"";
    return false;
  }
  p.linearInterpolation = interp == "linear";
  preset = std::move(p);
  return true;
}

const std::vector<TransferPreset>& builtinPresets() {
  static const std::vector<TransferPreset> presets = [] {
    initPresetResources();
    std::vector<TransferPreset> list;
    for (const char* id : {"ct-skin-bone", "ct-bone", "ct-soft-tissue", "mri", "grey-ramp"}) {
      QFile f(QString(":/presets/%1.json").arg(id));
      TransferPreset p;
      QString error;
      // A built-in that fails to parse is a build defect; the test suite parses every one.
      if (f.open(QIODevice::ReadOnly) && parsePreset(f.readAll(), p, error)) {
        list.push_back(std::move(p));
      }
    }
    return list;
  }();
  return presets;
}

const TransferPreset* findPreset(const std::string& id) {
  for (const auto& p : builtinPresets()) {
    if (p.id == id) {
      return &p;
    }
  }
  return nullptr;
}

std::string presetIdList() {
  std::string s;
  for (const auto& p : builtinPresets()) {
    s += (s.empty() ? "" : ", ") + p.id;
  }
  return s;
}

const TransferPreset& defaultPresetFor(const std::string& modality, double minValue) {
  constexpr double kAirHounsfield = -500.0; // CT air is about -1000 HU; no MR volume goes there
  const char* id = "grey-ramp";
  if (modality == "CT" || (modality.empty() && minValue < kAirHounsfield)) {
    id = "ct-skin-bone";
  } else if (modality == "MR") {
    id = "mri";
  }
  const TransferPreset* p = findPreset(id);
  return p ? *p : builtinPresets().front();
}

void applyPreset(const TransferPreset& preset, double minValue, double maxValue,
                 vtkVolumeProperty* property) {
  const double span = maxValue > minValue ? maxValue - minValue : 1.0;
  auto at = [&](double x) {
    return preset.range == PresetRange::Relative ? minValue + x * span : x;
  };
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (const auto& c : preset.color) {
    color->AddRGBPoint(at(c.x), c.r, c.g, c.b);
  }
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (const auto& a : preset.opacity) {
    opacity->AddPoint(at(a.x), a.a);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  if (preset.gradientOpacity.empty()) {
    property->DisableGradientOpacityOn();
  } else {
    auto gradient = vtkSmartPointer<vtkPiecewiseFunction>::New();
    for (const auto& a : preset.gradientOpacity) {
      gradient->AddPoint(a.x, a.a); // gradient magnitudes are never range-relative
    }
    property->SetGradientOpacity(gradient);
    property->DisableGradientOpacityOff();
  }
  property->SetShade(preset.shade ? 1 : 0);
  property->SetAmbient(preset.ambient);
  property->SetDiffuse(preset.diffuse);
  property->SetSpecular(preset.specular);
  property->SetSpecularPower(preset.specularPower);
  if (preset.linearInterpolation) {
    property->SetInterpolationTypeToLinear();
  } else {
    property->SetInterpolationTypeToNearest();
  }
}

} // namespace voxlab
