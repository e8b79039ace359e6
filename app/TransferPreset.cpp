#include "TransferPreset.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QSaveFile>
#include <QStandardPaths>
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
  const QJsonArray points = v.toArray();
  if (points.size() > static_cast<qsizetype>(kMaxPresetPoints)) {
    error = QString("\"%1\" holds %2 points (at most %3)").arg(key).arg(points.size()).arg(kMaxPresetPoints);
    return false;
  }
  out.reserve(static_cast<std::size_t>(points.size()));
  double previous = -1e300;
  for (const QJsonValue& p : points) {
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
  return parsePresetObject(doc.object(), preset, error);
}

bool parsePresetObject(const QJsonObject& o, TransferPreset& preset, QString& error) {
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
  const QJsonValue tv = o.value("technique");
  if (!tv.isUndefined()) {
    const QJsonObject t = tv.toObject();
    if (t.contains("mode")) {
      core::RenderMode m;
      if (!core::parseMode(t.value("mode").toString().toStdString(), m)) {
        error = "\"technique.mode\" must be one of slicer, mip, minip, composite, iso, levoy";
        return false;
      }
      p.mode = m;
    }
    p.stepVoxels = t.value("stepVoxels").toDouble(0.0);
    if (p.stepVoxels < 0.0) {
      error = "\"technique.stepVoxels\" must not be negative";
      return false;
    }
    if (t.contains("interactive")) p.interactive = t.value("interactive").toBool(true);
  }
  preset = std::move(p);
  return true;
}

QJsonObject presetToJson(const TransferPreset& p) {
  QJsonObject o;
  o["id"] = QString::fromStdString(p.id);
  o["name"] = QString::fromStdString(p.name);
  o["description"] = QString::fromStdString(p.description);
  o["modality"] = QString::fromStdString(p.modality);
  o["range"] = p.range == PresetRange::Absolute ? "absolute" : "relative";
  QJsonArray color, opacity, gradient;
  for (const auto& c : p.color) color.append(QJsonArray{c.x, c.r, c.g, c.b});
  for (const auto& a : p.opacity) opacity.append(QJsonArray{a.x, a.a});
  for (const auto& a : p.gradientOpacity) gradient.append(QJsonArray{a.x, a.a});
  o["color"] = color;
  o["opacity"] = opacity;
  if (!gradient.isEmpty()) o["gradientOpacity"] = gradient;
  o["shading"] = QJsonObject{{"enabled", p.shade}, {"ambient", p.ambient}, {"diffuse", p.diffuse},
                             {"specular", p.specular}, {"specularPower", p.specularPower}};
  o["interpolation"] = p.linearInterpolation ? "linear" : "nearest";
  QJsonObject t;
  if (p.mode) t["mode"] = core::modeName(*p.mode);
  if (p.stepVoxels > 0) t["stepVoxels"] = p.stepVoxels;
  if (p.interactive) t["interactive"] = *p.interactive;
  if (!t.isEmpty()) o["technique"] = t;
  return o;
}

const std::vector<TransferPreset>& builtinPresets() {
  static const std::vector<TransferPreset> presets = [] {
    initPresetResources();
    std::vector<TransferPreset> list;
    for (const char* id : {"ct-skin-bone", "ct-bone", "ct-soft-tissue", "mri", "grey-ramp", "ct-mip"}) {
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

QString userPresetDir() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/presets";
}

std::vector<TransferPreset> userPresets() {
  std::vector<TransferPreset> list;
  const QDir dir(userPresetDir());
  for (const QString& name : dir.entryList({"*.json"}, QDir::Files)) {
    QFile f(dir.filePath(name));
    TransferPreset p;
    QString error;
    if (f.open(QIODevice::ReadOnly) && parsePreset(f.readAll(), p, error) && !findPreset(p.id)) {
      list.push_back(std::move(p));
    }
  }
  std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return list;
}

bool saveUserPreset(const TransferPreset& preset, QString& error) {
  static const QRegularExpression fileSafe("^[A-Za-z0-9_-]+$");
  const QString id = QString::fromStdString(preset.id);
  if (!fileSafe.match(id).hasMatch()) {
    error = QString("a preset id may hold only letters, digits, '-' and '_' (got \"%1\")").arg(id);
    return false;
  }
  if (findPreset(preset.id)) {
    error = QString("\"%1\" is a built-in preset; choose another id").arg(id);
    return false;
  }
  if (!QDir().mkpath(userPresetDir())) {
    error = "cannot create " + userPresetDir();
    return false;
  }
  QSaveFile f(userPresetDir() + "/" + id + ".json");
  if (!f.open(QIODevice::WriteOnly) ||
      f.write(QJsonDocument(presetToJson(preset)).toJson()) < 0 || !f.commit()) {
    error = "cannot write " + f.fileName() + ": " + f.errorString();
    return false;
  }
  return true;
}

std::optional<TransferPreset> lookupPreset(const std::string& id) {
  if (const TransferPreset* p = findPreset(id)) return *p;
  for (auto& p : userPresets()) {
    if (p.id == id) return std::move(p);
  }
  return std::nullopt;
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

namespace {
// Sorted by x, one point per x (the last of equal ones, as AddPoint replaces): what VTK's
// functions hold. Points from presets and the editor are sorted already (checked in O(n)).
template <typename P> void sortUnique(std::vector<P>& points) {
  auto byX = [](const P& a, const P& b) { return a.x < b.x; };
  if (!std::is_sorted(points.begin(), points.end(), byX)) std::stable_sort(points.begin(), points.end(), byX);
  std::vector<P> unique;
  unique.reserve(points.size());
  for (const P& p : points) {
    if (!unique.empty() && unique.back().x == p.x) unique.back() = p;
    else unique.push_back(p);
  }
  points.swap(unique);
}

// The piecewise-linear colour between sorted points at x (constant beyond the ends), as VTK
// evaluates an RGB function; `hint` walks forward with increasing x, so a sweep is linear.
ColorPoint colorBetween(const std::vector<ColorPoint>& points, double x, std::size_t& hint) {
  while (hint + 1 < points.size() && points[hint + 1].x <= x) ++hint;
  const ColorPoint& a = points[hint];
  if (x <= a.x || hint + 1 == points.size()) return {x, a.r, a.g, a.b};
  const ColorPoint& b = points[hint + 1];
  const double t = (x - a.x) / (b.x - a.x);
  return {x, a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}
} // namespace

void fillVtkOpacity(vtkPiecewiseFunction* f, std::vector<OpacityPoint> points) {
  sortUnique(points);
  std::vector<double> flat;
  flat.reserve(points.size() * 2);
  for (const auto& a : points) flat.insert(flat.end(), {a.x, a.a});
  f->RemoveAllPoints();
  if (!points.empty()) f->FillFromDataPointer(static_cast<int>(points.size()), flat.data());
}

void fillVtkColor(vtkColorTransferFunction* f, std::vector<ColorPoint> points) {
  sortUnique(points);
  f->RemoveAllPoints();
  if (points.size() <= kExactVtkColorNodes) {
    for (const auto& c : points) f->AddRGBPoint(c.x, c.r, c.g, c.b);
    return;
  }
  std::vector<double> table;
  table.reserve(3 * kVtkColorTableNodes);
  const double x0 = points.front().x, x1 = points.back().x;
  // Sampled where BuildFunctionFromTable puts its nodes (x0 + i * step, VTK's own arithmetic).
  const double step = (x1 - x0) / static_cast<double>(kVtkColorTableNodes - 1);
  std::size_t hint = 0;
  for (std::size_t i = 0; i < kVtkColorTableNodes; ++i) {
    const ColorPoint c = colorBetween(points, x0 + step * static_cast<double>(i), hint);
    table.insert(table.end(), {c.r, c.g, c.b});
  }
  f->BuildFunctionFromTable(x0, x1, static_cast<int>(kVtkColorTableNodes), table.data());
}

void applyPreset(const TransferPreset& preset, double minValue, double maxValue,
                 vtkVolumeProperty* property) {
  const double span = maxValue > minValue ? maxValue - minValue : 1.0;
  auto at = [&](double x) {
    return preset.range == PresetRange::Relative ? minValue + x * span : x;
  };
  std::vector<ColorPoint> colorPoints = preset.color;
  for (auto& c : colorPoints) c.x = at(c.x);
  std::vector<OpacityPoint> opacityPoints = preset.opacity;
  for (auto& a : opacityPoints) a.x = at(a.x);
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  fillVtkColor(color, std::move(colorPoints));
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  fillVtkOpacity(opacity, std::move(opacityPoints));
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  if (preset.gradientOpacity.empty()) {
    property->DisableGradientOpacityOn();
  } else {
    auto gradient = vtkSmartPointer<vtkPiecewiseFunction>::New();
    fillVtkOpacity(gradient, preset.gradientOpacity); // gradient magnitudes are never range-relative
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
