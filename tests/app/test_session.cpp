// Sessions: JSON round trip, atomic save, and broken files that leave the state alone.
#include "SceneSetup.h"
#include "Session.h"

#include <catch2/catch.hpp>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>

#include <algorithm>
#include <csignal>
#include <filesystem>

#include <sys/resource.h>

using namespace voxlab;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {
const QString kOut = QString::fromUtf8(VOXLAB_TEST_OUTPUT);

Session sampleSession() {
  Session s;
  s.source = "generated:sphere:32";
  s.modality = "";
  s.presetId = "ct-bone";
  s.camera.valid = true;
  s.camera.position[0] = 10.5;
  s.camera.viewUp[1] = 1.0;
  s.camera.viewAngle = 25.0;
  s.sideBySide = true;
  s.linked = true;
  SideSettings& left = s.side(0);
  left.mapper = "voxlab";
  left.mode = core::RenderMode::Isosurface;
  left.shading = {true, 0.25, 0.6, 0.4, 32.0};
  left.linearInterpolation = false;
  left.stepVoxels = 0.75;
  left.interactive = false;
  left.interactiveImageFactor = 3;
  left.threads = 1;
  left.front.isoValue = 0.4f;
  left.front.isoColor = Rgb{0.9f, 0.1f, 0.2f};
  left.backMode = core::RenderMode::Levoy;
  left.back.levoyBase = 0.6f;
  left.back.levoyRadiusFraction = 0.2f;
  left.back.levoyColor = Rgb{0.1f, 0.2f, 0.3f};
  left.back.levoyOpacity = 0.8f;
  left.backTransfer = TransferChoice::Front;
  s.side(1).mapper = "fixedpoint";
  s.side(1).mode = core::RenderMode::Mip;
  s.transfer[0] = TransferFunction(0.0, 1.0);
  s.transfer[0].insertOpacity({0.3, 0.125});
  s.transfer[1] = TransferFunction(0.0, 1.0);
  s.transfer[1].insertColor({0.5, 1.0, 0.0, 0.0});
  s.plane.enabled = true;
  s.plane.setNormal(1, 1, 0);
  s.plane.offset = -2.5;
  s.crop.enabled = true;
  const double crop[6] = {1.5, 40.25, 0.0, 64.0, 8.0, 33.0};
  std::copy(crop, crop + 6, s.crop.bounds);
  return s;
}

void checkSame(const Session& a, const Session& b) {
  CHECK(a.source == b.source);
  CHECK(a.presetId == b.presetId);
  CHECK(a.camera.valid == b.camera.valid);
  CHECK(a.camera.position[0] == b.camera.position[0]);
  CHECK(a.camera.viewAngle == b.camera.viewAngle);
  CHECK(a.sideBySide == b.sideBySide);
  CHECK(a.linked == b.linked);
  CHECK(a.sides[0] == b.sides[0]);
  CHECK(a.sides[1] == b.sides[1]);
  CHECK(a.transfer[0] == b.transfer[0]);
  CHECK(a.transfer[1] == b.transfer[1]);
  CHECK(a.plane == b.plane);
  CHECK(a.crop == b.crop);
}
} // namespace

TEST_CASE("a session round-trips through JSON", "[app][session]") {
  const Session original = sampleSession();
  Session back;
  QString error;
  REQUIRE(sessionFromJson(QJsonDocument(sessionToJson(original)).toJson(), back, error));
  checkSame(original, back);
  // "auto" values survive too (NaN is not JSON).
  CHECK(std::isnan(back.side(0).back.isoValue));
  CHECK_FALSE(back.side(0).back.isoColor.has_value());
}

TEST_CASE("sessions are saved and read back from disk", "[app][session]") {
  const QString path = kOut + "/session_roundtrip.json";
  QFile::remove(path);
  QString error;
  REQUIRE(saveSession(path, sampleSession(), error));
  Session back;
  REQUIRE(loadSession(path, back, error));
  checkSame(sampleSession(), back);
  CHECK_FALSE(saveSession("/nonexistent-dir/x.json", sampleSession(), error));
  CHECK_THAT(error.toStdString(), Contains("/nonexistent-dir/x.json"));
}

TEST_CASE("a save that fails while writing leaves the old session intact", "[app][session]") {
  // A real write failure, even as root: a file-size limit below the new session's size makes
  // write() fail with EFBIG (SIGXFSZ ignored), as a full disk would.
  const QString dirPath = kOut + "/atomic_save";
  QDir(dirPath).removeRecursively();
  REQUIRE(QDir().mkpath(dirPath));
  const QString path = dirPath + "/session.json";
  Session old = sampleSession();
  old.source = "generated:ramp:8";
  QString error;
  REQUIRE(saveSession(path, old, error));
  QFile f(path);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QByteArray oldBytes = f.readAll();
  f.close();
  REQUIRE(oldBytes.size() > 1000);

  Session bigger = sampleSession();
  bigger.source = std::string(4000, 'x'); // well over the limit below
  rlimit saved{};
  REQUIRE(getrlimit(RLIMIT_FSIZE, &saved) == 0);
  void (*previous)(int) = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = static_cast<rlim_t>(oldBytes.size() / 2);
  REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
  const bool saved2 = saveSession(path, bigger, error);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);

  CHECK_FALSE(saved2);
  CHECK_THAT(error.toStdString(), Contains(path.toStdString()));
  REQUIRE(f.open(QIODevice::ReadOnly));
  CHECK(f.readAll() == oldBytes); // byte for byte the old session
  f.close();
  Session back;
  REQUIRE(loadSession(path, back, error));
  CHECK(back.source == "generated:ramp:8");
  // No half-written temporary file is left beside it.
  CHECK(QDir(dirPath).entryList(QDir::Files | QDir::Hidden) == QStringList{"session.json"});
}

TEST_CASE("a broken session is refused with the reason and changes nothing", "[app][session][errors]") {
  const Session before = sampleSession();
  Session state = before;
  QString error;
  auto refuse = [&](const QByteArray& json, const char* reason) {
    INFO(json.toStdString());
    CHECK_FALSE(sessionFromJson(json, state, error));
    CHECK_THAT(error.toStdString(), Contains(reason));
    checkSame(before, state);
  };
  refuse("{\"voxlabSession\": 1,", "invalid JSON");
  refuse("[]", "not a VoxLab session");
  refuse(R"({"voxlabSession": 99, "source": "x"})", "newer");
  refuse(R"({"voxlabSession": 1})", "\"source\" is missing");
  QJsonObject good = sessionToJson(before);
  auto mutate = [&](const char* key, const QJsonValue& v) {
    QJsonObject o = good;
    o[key] = v;
    return QJsonDocument(o).toJson();
  };
  refuse(mutate("sides", QJsonArray{}), "\"sides\"");
  refuse(mutate("plane", QJsonObject{{"normal", QJsonArray{0, 0, 0}}}), "plane.normal");
  refuse(mutate("crop", QJsonObject{{"enabled", true}, {"bounds", QJsonArray{0, 1, 0, 1, 0}}}), "\"crop.bounds\" must be [xmin, xmax");
  refuse(mutate("crop", QJsonObject{{"enabled", true}, {"bounds", QJsonArray{0, 1, 5, 2, 0, 1}}}), "each min at most its max");
  refuse(mutate("crop", QJsonObject{{"enabled", "yes"}, {"bounds", QJsonArray{0, 1, 0, 1, 0, 1}}}), "\"crop.enabled\"");
  refuse(mutate("crop", QJsonObject{{"enabled", true}}), "\"crop.bounds\" is missing");
  refuse(mutate("crop", 3), "\"crop\" must be an object");
  QJsonArray sides = good["sides"].toArray();
  QJsonObject left = sides[0].toObject();
  left["mode"] = "hologram";
  sides[0] = left;
  refuse(mutate("sides", sides), "sides[0].mode");
  left["mode"] = "mip";
  QJsonObject front = left["front"].toObject();
  front["isoColor"] = QJsonArray{0.5, 2.0, 0.0};
  left["front"] = front;
  sides[0] = left;
  refuse(mutate("sides", sides), "sides[0].front.isoColor");
  QJsonArray tfs = good["transferFunctions"].toArray();
  QJsonObject tf = tfs[1].toObject();
  tf["opacity"] = QJsonArray{QJsonArray{1.0, 0.0}, QJsonArray{0.0, 1.0}};
  tfs[1] = tf;
  refuse(mutate("transferFunctions", tfs), "transferFunctions[1]");

  const QString path = kOut + "/session_broken.json";
  QFile f(path);
  REQUIRE(f.open(QIODevice::WriteOnly));
  f.write("{ not json");
  f.close();
  CHECK_FALSE(loadSession(path, state, error));
  CHECK_THAT(error.toStdString(), Contains("session_broken.json"));
  checkSame(before, state);
  CHECK_FALSE(loadSession(kOut + "/no_such_session.json", state, error));
  CHECK_THAT(error.toStdString(), Contains("cannot read"));
}

TEST_CASE("a session from before the crop box loads with the crop off", "[app][session][crop]") {
  QJsonObject old = sessionToJson(sampleSession());
  old.remove("crop");
  Session back;
  QString error;
  REQUIRE(sessionFromJson(QJsonDocument(old).toJson(), back, error));
  CHECK_FALSE(back.crop.enabled);
  CHECK(back.plane == sampleSession().plane); // the rest reads as before
  CHECK(back.sides[0] == sampleSession().sides[0]);
}

TEST_CASE("a crop box fits a volume only inside its bounds, with each min below its max", "[app][session][crop]") {
  const double volume[6] = {0, 63, -10, 10, 5, 5.5};
  CropBox c;
  CHECK_FALSE(c.fits(volume)); // a fresh box (all zeros) is empty
  c.reset(volume);
  CHECK(c.fits(volume));
  CHECK_FALSE(c.enabled); // reset keeps whether it crops
  c.bounds[1] = 63.0 + 1e-9; // a rounding error over the edge still fits
  CHECK(c.fits(volume));
  c.bounds[1] = 63.5;
  CHECK_FALSE(c.fits(volume));
  c.bounds[1] = 20.0;
  c.bounds[2] = 10.0; // ymin == ymax on a volume 20 thick
  CHECK_FALSE(c.fits(volume));
  const double slice[6] = {0, 63, 0, 63, 7, 7}; // one slice: the box is flat there too
  CropBox flat;
  flat.reset(slice);
  CHECK(flat.fits(slice));
}

TEST_CASE("a session builds the properties and techniques of both sides", "[app][session]") {
  const Session s = sampleSession();
  VolumeInfo info;
  info.dims[0] = info.dims[1] = info.dims[2] = 33;
  info.spacing[0] = info.spacing[1] = info.spacing[2] = 2.0;
  info.origin[0] = info.origin[1] = info.origin[2] = 0.0;
  info.range[0] = 0.0;
  info.range[1] = 1.0;
  SceneSetup setup;
  buildScene(s, info, setup);
  const Technique& t = setup.technique[0];
  CHECK(t.mode == core::RenderMode::Isosurface);
  CHECK(t.backMode == core::RenderMode::Levoy);
  CHECK(t.front.isoValue == 0.4f);
  CHECK(t.sampleDistance == 1.5); // 0.75 voxels of 2 world units
  CHECK_FALSE(t.interactiveAdjust);
  CHECK(t.threads == 1);
  CHECK(t.cutPlane);
  // Centre (32, 32, 32) moved 2.5 back along (1, 1, 0)/sqrt(2).
  CHECK_THAT(t.planePoint[0], WithinAbs(32.0 - 2.5 / std::sqrt(2.0), 1e-9));
  CHECK_THAT(t.planePoint[2], WithinAbs(32.0, 1e-9));
  REQUIRE(t.backProperty != nullptr);
  CHECK(setup.property[0]->GetShade() == 1);
  CHECK(setup.property[0]->GetSpecularPower() == 32.0);
  CHECK(setup.property[0]->GetInterpolationType() == VTK_NEAREST_INTERPOLATION);
  CHECK_THAT(setup.property[0]->GetScalarOpacity()->GetValue(0.3), WithinAbs(0.125, 1e-9));
  // The left side's back uses the front function (backTransfer = Front), the right side's the back one.
  CHECK_THAT(setup.back[0]->GetScalarOpacity()->GetValue(0.3), WithinAbs(0.125, 1e-9));
  CHECK_THAT(setup.back[1]->GetScalarOpacity()->GetValue(0.3), WithinAbs(0.3, 1e-9));
  CHECK(setup.technique[1].mode == core::RenderMode::Mip);
  // The crop box crops both sides with the same planes.
  for (const Technique& side : setup.technique) {
    CHECK(side.cropping);
    CHECK(std::equal(s.crop.bounds, s.crop.bounds + 6, side.croppingPlanes));
  }

  vtkNew<vtkCamera> cam;
  applyCamera(s.camera, cam);
  const CameraState c = captureCamera(cam);
  CHECK(c.position[0] == 10.5);
  CHECK(c.viewAngle == 25.0);
}
