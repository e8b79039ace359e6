#include "Session.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <cmath>

#include "io/HeaderFile.h"

namespace voxlab {
namespace {

// Ranges of what a session may hold: beyond them VTK or TBB misbehave (threads of 100000 crash
// TBB's start-up), or the value is not something the viewer could have written.
constexpr double kMaxCoordinate = 1e9;
constexpr double kMaxStepVoxels = 64;
constexpr double kMaxThreads = 256;
constexpr double kMaxDicomSeries = 10000;
constexpr qint64 kMaxSessionBytes = 64 << 20; // a session with 2 x 100000 points is ~10 MB

QJsonArray vec3(const double v[3]) { return QJsonArray{v[0], v[1], v[2]}; }

QJsonValue rgbJson(const std::optional<Rgb>& c) {
  return c ? QJsonValue(QJsonArray{(*c)[0], (*c)[1], (*c)[2]}) : QJsonValue("auto");
}

QJsonValue autoNumber(float v) { return std::isnan(v) ? QJsonValue("auto") : QJsonValue(v); }

QJsonObject lookJson(const SideLook& l) {
  return {{"isoValue", autoNumber(l.isoValue)}, {"isoColor", rgbJson(l.isoColor)},
          {"levoyBase", autoNumber(l.levoyBase)}, {"levoyRadiusFraction", l.levoyRadiusFraction},
          {"levoyColor", rgbJson(l.levoyColor)}, {"levoyOpacity", l.levoyOpacity}};
}

QJsonObject sideJson(const SideSettings& s) {
  return {{"mapper", QString::fromStdString(s.mapper)},
          {"mode", core::modeName(s.mode)},
          {"shading", QJsonObject{{"enabled", s.shading.enabled}, {"ambient", s.shading.ambient},
                                  {"diffuse", s.shading.diffuse}, {"specular", s.shading.specular},
                                  {"specularPower", s.shading.specularPower}}},
          {"interpolation", s.linearInterpolation ? "linear" : "nearest"},
          {"stepVoxels", s.stepVoxels},
          {"interactive", s.interactive},
          {"interactiveImageFactor", s.interactiveImageFactor},
          {"interactiveStepFactor", s.interactiveStepFactor},
          {"threads", s.threads},
          {"front", lookJson(s.front)},
          {"backMode", core::modeName(s.backMode)},
          {"back", lookJson(s.back)},
          {"frontTransfer", s.frontTransfer == TransferChoice::Front ? "front" : "back"},
          {"backTransfer", s.backTransfer == TransferChoice::Front ? "front" : "back"}};
}

// Readers: each returns false with `error` naming the member ("sides[1].front.isoColor").
struct Reader {
  QString& error;

  bool fail(const QString& where, const QString& what) {
    error = QString("\"%1\" %2").arg(where, what);
    return false;
  }
  bool number(const QJsonObject& o, const QString& key, const QString& where, double& out, bool required = false) {
    const QJsonValue v = o.value(key);
    if (v.isUndefined()) return !required || fail(where + key, "is missing");
    if (!v.isDouble() || !std::isfinite(v.toDouble())) return fail(where + key, "must be a number");
    out = v.toDouble();
    return true;
  }
  bool autoFloat(const QJsonObject& o, const QString& key, const QString& where, float& out) {
    const QJsonValue v = o.value(key);
    if (v.isUndefined() || v.toString() == "auto") {
      out = std::numeric_limits<float>::quiet_NaN();
      return true;
    }
    if (!v.isDouble() || !(std::abs(v.toDouble()) <= 1e30)) return fail(where + key, "must be a number or \"auto\"");
    out = static_cast<float>(v.toDouble());
    return true;
  }
  // A number that must lie within [lo, hi] (a missing one keeps `out`).
  bool ranged(const QJsonObject& o, const QString& key, const QString& where, double& out, double lo, double hi) {
    if (!number(o, key, where, out)) return false;
    if (out < lo || out > hi) return fail(where + key, QString("must be within %1..%2").arg(lo).arg(hi));
    return true;
  }
  bool vector3(const QJsonValue& v, const QString& where, double out[3]) {
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3) return fail(where, "must be an array of 3 numbers");
    for (int i = 0; i < 3; ++i) {
      if (!a[i].isDouble() || !std::isfinite(a[i].toDouble())) return fail(where, "must be an array of 3 numbers");
      if (std::abs(a[i].toDouble()) > kMaxCoordinate) return fail(where, QString("must hold values within +-%1").arg(kMaxCoordinate));
      out[i] = a[i].toDouble();
    }
    return true;
  }
  bool color(const QJsonObject& o, const QString& key, const QString& where, std::optional<Rgb>& out) {
    const QJsonValue v = o.value(key);
    if (v.isUndefined() || v.toString() == "auto") {
      out.reset();
      return true;
    }
    double c[3];
    if (!vector3(v, where + key, c)) return false;
    for (double x : c) {
      if (x < 0.0 || x > 1.0) return fail(where + key, "must hold values within 0..1");
    }
    out = Rgb{static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
    return true;
  }
  bool mode(const QJsonObject& o, const QString& key, const QString& where, core::RenderMode& out) {
    const QJsonValue v = o.value(key);
    if (v.isUndefined()) return true;
    if (!core::parseMode(v.toString().toStdString(), out)) {
      return fail(where + key, "must be one of slicer, mip, minip, composite, iso, levoy");
    }
    return true;
  }
  bool transferChoice(const QJsonObject& o, const QString& key, const QString& where, TransferChoice& out) {
    const QString v = o.value(key).toString(out == TransferChoice::Front ? "front" : "back");
    if (v != "front" && v != "back") return fail(where + key, "must be \"front\" or \"back\"");
    out = v == "front" ? TransferChoice::Front : TransferChoice::Back;
    return true;
  }
  bool look(const QJsonObject& o, const QString& where, SideLook& l) {
    double radius = l.levoyRadiusFraction, opacity = l.levoyOpacity;
    if (!autoFloat(o, "isoValue", where, l.isoValue) || !color(o, "isoColor", where, l.isoColor) ||
        !autoFloat(o, "levoyBase", where, l.levoyBase) || !number(o, "levoyRadiusFraction", where, radius) ||
        !color(o, "levoyColor", where, l.levoyColor) || !number(o, "levoyOpacity", where, opacity)) {
      return false;
    }
    if (radius <= 0.0 || radius > 1.0) return fail(where + "levoyRadiusFraction", "must be within (0, 1]");
    if (opacity < 0.0 || opacity > 1.0) return fail(where + "levoyOpacity", "must be within 0..1");
    l.levoyRadiusFraction = static_cast<float>(radius);
    l.levoyOpacity = static_cast<float>(opacity);
    return true;
  }
  bool crop(const QJsonValue& v, CropBox& c) {
    if (!v.isObject()) return fail("crop", "must be an object");
    const QJsonObject o = v.toObject();
    const QJsonValue enabled = o.value("enabled");
    if (!enabled.isUndefined() && !enabled.isBool()) return fail("crop.enabled", "must be true or false");
    c.enabled = enabled.toBool(false);
    const QJsonArray b = o.value("bounds").toArray();
    const QString shape = "must be [xmin, xmax, ymin, ymax, zmin, zmax] with each min at most its max";
    if (!o.contains("bounds")) return !c.enabled || fail("crop.bounds", "is missing");
    if (b.size() != 6) return fail("crop.bounds", shape);
    for (int i = 0; i < 6; ++i) {
      if (!b[i].isDouble() || !std::isfinite(b[i].toDouble())) return fail("crop.bounds", shape);
      if (std::abs(b[i].toDouble()) > kMaxCoordinate) return fail("crop.bounds", QString("must hold values within +-%1").arg(kMaxCoordinate));
      c.bounds[i] = b[i].toDouble();
    }
    for (int a = 0; a < 3; ++a) {
      if (c.bounds[2 * a] > c.bounds[2 * a + 1]) return fail("crop.bounds", shape);
    }
    return true;
  }
  bool side(const QJsonValue& v, const QString& where, SideSettings& s) {
    if (!v.isObject()) return fail(where, "must be an object");
    const QJsonObject o = v.toObject();
    s.mapper = o.value("mapper").toString(QString::fromStdString(s.mapper)).toStdString();
    const QJsonObject sh = o.value("shading").toObject();
    s.shading.enabled = sh.value("enabled").toBool(s.shading.enabled);
    double imageFactor = s.interactiveImageFactor, threads = s.threads;
    const QString interp = o.value("interpolation").toString("linear");
    if (interp != "linear" && interp != "nearest") return fail(where + "interpolation", "must be \"linear\" or \"nearest\"");
    s.linearInterpolation = interp == "linear";
    s.interactive = o.value("interactive").toBool(s.interactive);
    if (!mode(o, "mode", where, s.mode) || !mode(o, "backMode", where, s.backMode) ||
        !ranged(sh, "ambient", where + "shading.", s.shading.ambient, 0, 1) ||
        !ranged(sh, "diffuse", where + "shading.", s.shading.diffuse, 0, 1) ||
        !ranged(sh, "specular", where + "shading.", s.shading.specular, 0, 1) ||
        !ranged(sh, "specularPower", where + "shading.", s.shading.specularPower, 0, 128) ||
        !ranged(o, "stepVoxels", where, s.stepVoxels, 0, kMaxStepVoxels) ||
        !number(o, "interactiveImageFactor", where, imageFactor) ||
        !ranged(o, "interactiveStepFactor", where, s.interactiveStepFactor, 1, 16) ||
        !ranged(o, "threads", where, threads, 0, kMaxThreads) ||
        !look(o.value("front").toObject(), where + "front.", s.front) ||
        !look(o.value("back").toObject(), where + "back.", s.back) ||
        !transferChoice(o, "frontTransfer", where, s.frontTransfer) ||
        !transferChoice(o, "backTransfer", where, s.backTransfer)) {
      return false;
    }
    if (imageFactor < 1 || imageFactor > 16) return fail(where + "interactiveImageFactor", "must be within 1..16");
    if (threads != std::floor(threads)) return fail(where + "threads", "must be a whole number");
    s.interactiveImageFactor = static_cast<int>(imageFactor);
    s.threads = static_cast<int>(threads);
    return true;
  }
};

} // namespace

QJsonObject sessionToJson(const Session& s) {
  QJsonObject camera{{"position", vec3(s.camera.position)}, {"focalPoint", vec3(s.camera.focalPoint)},
                     {"viewUp", vec3(s.camera.viewUp)}, {"viewAngle", s.camera.viewAngle},
                     {"parallel", s.camera.parallel}, {"parallelScale", s.camera.parallelScale}};
  QJsonArray transfers;
  for (const TransferFunction& tf : s.transfer) {
    QJsonObject o = tf.toJson();
    o["dataRange"] = QJsonArray{tf.lo(), tf.hi()};
    transfers.append(o);
  }
  QJsonObject o{{"voxlabSession", kSessionFormatVersion},
                {"source", QString::fromStdString(s.source)},
                {"modality", QString::fromStdString(s.modality)},
                {"dicomSeries", s.dicomSeries},
                {"preset", QString::fromStdString(s.presetId)},
                {"layout", s.sideBySide ? "side-by-side" : "single"},
                {"linked", s.linked},
                {"sides", QJsonArray{sideJson(s.sides[0]), sideJson(s.sides[1])}},
                {"transferFunctions", transfers},
                {"plane", QJsonObject{{"enabled", s.plane.enabled}, {"normal", vec3(s.plane.normal)},
                                      {"offset", s.plane.offset}}},
                {"crop", QJsonObject{{"enabled", s.crop.enabled},
                                     {"bounds", QJsonArray{s.crop.bounds[0], s.crop.bounds[1], s.crop.bounds[2],
                                                           s.crop.bounds[3], s.crop.bounds[4], s.crop.bounds[5]}}}}};
  if (s.camera.valid) o["camera"] = camera;
  o["slab"] = QJsonObject{{"enabled", s.slab.enabled}, {"thickness", s.slab.thickness}};
  return o;
}

bool sessionFromJson(const QByteArray& json, Session& out, QString& error) {
  QJsonParseError pe;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
  if (pe.error != QJsonParseError::NoError) {
    error = QString("invalid JSON at offset %1: %2").arg(pe.offset).arg(pe.errorString());
    return false;
  }
  if (!doc.isObject() || !doc.object().contains("voxlabSession")) {
    error = "not a VoxLab session (a JSON object with \"voxlabSession\" is expected)";
    return false;
  }
  const QJsonObject o = doc.object();
  if (o.value("voxlabSession").toInt() > kSessionFormatVersion) {
    error = QString("session format %1 is newer than this VoxLab reads (%2)")
                .arg(o.value("voxlabSession").toInt()).arg(kSessionFormatVersion);
    return false;
  }
  Reader r{error};
  Session s;
  s.source = o.value("source").toString().toStdString();
  if (s.source.empty()) return r.fail("source", "is missing");
  s.modality = o.value("modality").toString().toStdString();
  const QJsonValue series = o.value("dicomSeries");
  if (!series.isUndefined()) {
    const double d = series.toDouble(-1);
    if (!series.isDouble() || d != std::floor(d) || d < 0 || d > kMaxDicomSeries)
      return r.fail("dicomSeries", QString("must be a whole number within 0..%1").arg(kMaxDicomSeries));
    s.dicomSeries = static_cast<int>(d);
  }
  s.presetId = o.value("preset").toString().toStdString();
  const QString layout = o.value("layout").toString("side-by-side");
  if (layout != "side-by-side" && layout != "single") return r.fail("layout", "must be \"side-by-side\" or \"single\"");
  s.sideBySide = layout == "side-by-side";
  s.linked = o.value("linked").toBool(false);
  if (o.contains("camera")) {
    const QJsonObject c = o.value("camera").toObject();
    if (!r.vector3(c.value("position"), "camera.position", s.camera.position) ||
        !r.vector3(c.value("focalPoint"), "camera.focalPoint", s.camera.focalPoint) ||
        !r.vector3(c.value("viewUp"), "camera.viewUp", s.camera.viewUp) ||
        !r.number(c, "viewAngle", "camera.", s.camera.viewAngle) ||
        !r.number(c, "parallelScale", "camera.", s.camera.parallelScale)) {
      return false;
    }
    // VTK's fixed-point mapper corrupts its heap on a zero parallel scale; a zero view-up or a
    // camera on its focal point has no view direction.
    if (!(s.camera.viewAngle > 0.0 && s.camera.viewAngle < 180.0))
      return r.fail("camera.viewAngle", "must be within (0, 180) degrees");
    if (!(s.camera.parallelScale > 0.0 && s.camera.parallelScale <= kMaxCoordinate))
      return r.fail("camera.parallelScale", QString("must be > 0 and at most %1").arg(kMaxCoordinate));
    const double* up = s.camera.viewUp;
    if (up[0] == 0 && up[1] == 0 && up[2] == 0) return r.fail("camera.viewUp", "must not be zero");
    const double* p = s.camera.position;
    const double* f = s.camera.focalPoint;
    if (p[0] == f[0] && p[1] == f[1] && p[2] == f[2])
      return r.fail("camera.position", "must differ from camera.focalPoint");
    s.camera.parallel = c.value("parallel").toBool(false);
    s.camera.valid = true;
  }
  const QJsonArray sides = o.value("sides").toArray();
  if (sides.size() != 2) return r.fail("sides", "must be an array of two sides (left, right)");
  for (int i = 0; i < 2; ++i) {
    if (!r.side(sides[i], QString("sides[%1].").arg(i), s.side(i))) return false;
  }
  const QJsonArray tfs = o.value("transferFunctions").toArray();
  if (tfs.size() != 2) return r.fail("transferFunctions", "must be an array of two functions (front, back)");
  for (int i = 0; i < 2; ++i) {
    const QJsonObject t = tfs[i].toObject();
    const QJsonArray range = t.value("dataRange").toArray();
    const QString where = QString("transferFunctions[%1]").arg(i);
    if (range.size() != 2 || !range[0].isDouble() || !range[1].isDouble() ||
        !std::isfinite(range[0].toDouble()) || !std::isfinite(range[1].toDouble()) ||
        range[0].toDouble() > range[1].toDouble()) {
      return r.fail(where + ".dataRange", "must be [low, high] of finite numbers");
    }
    QString why;
    if (!TransferFunction::fromJson(t, range[0].toDouble(), range[1].toDouble(), s.transfer[static_cast<std::size_t>(i)], why)) {
      error = where + ": " + why;
      return false;
    }
  }
  const QJsonObject plane = o.value("plane").toObject();
  s.plane.enabled = plane.value("enabled").toBool(false);
  double n[3] = {0, 0, 1};
  if (plane.contains("normal") && !r.vector3(plane.value("normal"), "plane.normal", n)) return false;
  if (!s.plane.setNormal(n[0], n[1], n[2])) return r.fail("plane.normal", "must not be zero");
  if (!r.ranged(plane, "offset", "plane.", s.plane.offset, -kMaxCoordinate, kMaxCoordinate)) return false;
  if (o.contains("crop") && !r.crop(o.value("crop"), s.crop)) return false; // older sessions have none
  if (o.contains("slab")) { // older sessions have none: off
    const QJsonObject slab = o.value("slab").toObject();
    if (!o.value("slab").isObject()) return r.fail("slab", "must be an object");
    if (slab.contains("enabled") && !slab.value("enabled").isBool()) return r.fail("slab.enabled", "must be true or false");
    s.slab.enabled = slab.value("enabled").toBool(false);
    if (!r.ranged(slab, "thickness", "slab.", s.slab.thickness, kMinSlabThickness, kMaxCoordinate)) return false;
  }
  out = std::move(s);
  return true;
}

bool saveSession(const QString& path, const Session& session, QString& error) {
  QSaveFile f(path); // temporary file + rename: a crash never leaves half a session
  // Unbuffered, so that write() reports what really reached the file: with Qt's buffer a write
  // cut short at flush time (disk full, file-size limit) was committed as half a session.
  if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) {
    error = QString("cannot write %1: %2").arg(path, f.errorString());
    return false;
  }
  const QByteArray bytes = QJsonDocument(sessionToJson(session)).toJson();
  if (f.write(bytes) != bytes.size()) {
    error = QString("cannot write %1: %2").arg(path, f.errorString());
    f.cancelWriting(); // the old session stays as it was
    return false;
  }
  if (!f.commit()) {
    error = QString("cannot write %1: %2").arg(path, f.errorString());
    return false;
  }
  return true;
}

bool loadSession(const QString& path, Session& out, QString& error) {
  std::uint64_t bytes = 0;
  const std::string notRegular = header::regularFile(path.toStdString(), bytes);
  if (!notRegular.empty()) { // a FIFO would block the open
    error = QString("cannot read %1: %2").arg(path, QString::fromStdString(notRegular));
    return false;
  }
  if (bytes > static_cast<std::uint64_t>(kMaxSessionBytes)) {
    error = QString("%1 is not a valid session: %2 bytes (at most %3)").arg(path).arg(bytes).arg(kMaxSessionBytes);
    return false;
  }
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    error = QString("cannot read %1: %2").arg(path, f.errorString());
    return false;
  }
  Session s;
  QString why;
  if (!sessionFromJson(f.readAll(), s, why)) {
    error = QString("%1 is not a valid session: %2").arg(path, why);
    return false;
  }
  const QString source = QString::fromStdString(s.source);
  if (!source.startsWith("generated:") && QFileInfo(source).isRelative()) {
    s.source = QFileInfo(path).absoluteDir().absoluteFilePath(source).toStdString();
  }
  out = std::move(s);
  return true;
}

} // namespace voxlab
