// Limits of issue 10 outside the file readers: checked size products, the memory budget's
// arithmetic, the range of every number a session holds, and transfer functions with many points.
#include "MemoryBudget.h"
#include "Session.h"
#include "TransferFunction.h"
#include "TransferPreset.h"
#include "io/CheckedSize.h"

#include <catch2/catch.hpp>

#include <QJsonArray>
#include <QJsonDocument>

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

using namespace voxlab;
using Catch::Matchers::Contains;

TEST_CASE("size products are checked, never wrapped", "[app][limits][size]") {
  // The heap overflow of issue 10: this shape multiplies to 4096 in 64 bits.
  const VolumeSize wrap = volumeSize({308761441, 858001, 69632}, 1, 1);
  CHECK_FALSE(wrap.ok);
  CHECK_THAT(wrap.error, Contains("more voxels"));
  const VolumeSize ok = volumeSize({64, 64, 93}, 1, 2);
  REQUIRE(ok.ok);
  CHECK(ok.voxels == 64u * 64u * 93u);
  CHECK(ok.bytes == 64u * 64u * 93u * 2u);
  CHECK(volumeSize({1, 1, 1}, 4, 8).bytes == 32u);
  const VolumeSize negative = volumeSize({4, -64, 4});
  CHECK_FALSE(negative.ok);
  CHECK(negative.error == "dimension 2 is -64 (sizes must be positive)");
  CHECK_FALSE(volumeSize({0, 4, 4}).ok);
  CHECK_FALSE(volumeSize({4, 4, 4}, 0, 1).ok);
  // Voxels fit, bytes do not.
  CHECK_FALSE(volumeSize({1 << 20, 1 << 20}, 1 << 20, 1 << 20).ok);
  std::uint64_t out = 0;
  CHECK_FALSE(checkedMul(UINT64_MAX / 2 + 1, 2, out));
  CHECK(checkedMul(1u << 31, 1u << 31, out));
  CHECK(out == (1ull << 62));
}

TEST_CASE("the memory budget counts the renderer's derived data and saturates", "[app][limits][budget]") {
  CHECK(bytesNeededFor(100) == 100 * (1 + kRendererBytesPerRawByte));
  CHECK(bytesNeededFor(UINT64_MAX / 3) == UINT64_MAX);
  CHECK(memoryAvailableBytes() > 0); // /proc/meminfo is read on Linux
  setMemoryAvailableForTesting(1'000'000'000ull);
  CHECK(checkMemoryBudget(100'000'000ull).empty()); // 0.7 GB of 1 GB
  CHECK_THAT(checkMemoryBudget(200'000'000ull), Contains("needs 1.4 GB, 1.0 GB available"));
  setMemoryAvailableForTesting(0);
}

namespace {
Session validSession() {
  Session s;
  s.source = "generated:sphere:16";
  s.camera.valid = true;
  s.camera.position[2] = 5;
  s.camera.parallelScale = 7; // not the defaults, so "unchanged" below means something
  s.side(0).threads = 3;
  s.transfer = {TransferFunction(0, 100), TransferFunction(0, 100)};
  return s;
}

// The JSON of a valid session with one member replaced (path as "a.b" or "a[1].b").
QByteArray withMember(const std::function<void(QJsonObject&)>& edit) {
  QJsonObject o = sessionToJson(validSession());
  edit(o);
  return QJsonDocument(o).toJson();
}

template <typename F> void setIn(QJsonObject& o, const QString& key, F&& edit) {
  QJsonObject inner = o[key].toObject();
  edit(inner);
  o[key] = inner;
}
template <typename F> void setSide(QJsonObject& o, int i, F&& edit) {
  QJsonArray sides = o["sides"].toArray();
  QJsonObject side = sides[i].toObject();
  edit(side);
  sides[i] = side;
  o["sides"] = sides;
}
} // namespace

TEST_CASE("every number in a session has a range, checked with the field's name", "[app][limits][session]") {
  Session state = validSession();
  QString error;
  REQUIRE(sessionFromJson(withMember([](QJsonObject&) {}), state, error));
  REQUIRE(state.camera.parallelScale == 7);
  REQUIRE(state.side(0).threads == 3);
  struct Bad {
    std::function<void(QJsonObject&)> edit;
    const char* field;
    const char* why;
  };
  const Bad bad[] = {
      {[](QJsonObject& o) { setIn(o, "camera", [](QJsonObject& c) { c["parallelScale"] = 0; }); },
       "camera.parallelScale", "must be > 0"},
      {[](QJsonObject& o) { setIn(o, "camera", [](QJsonObject& c) { c["parallelScale"] = -3; }); },
       "camera.parallelScale", "must be > 0"},
      {[](QJsonObject& o) { setIn(o, "camera", [](QJsonObject& c) { c["viewAngle"] = 0; }); },
       "camera.viewAngle", "within (0, 180)"},
      {[](QJsonObject& o) { setIn(o, "camera", [](QJsonObject& c) { c["viewAngle"] = 720; }); },
       "camera.viewAngle", "within (0, 180)"},
      {[](QJsonObject& o) { setIn(o, "camera", [](QJsonObject& c) { c["viewUp"] = QJsonArray{0, 0, 0}; }); },
       "camera.viewUp", "must not be zero"},
      {[](QJsonObject& o) { setIn(o, "camera", [](QJsonObject& c) { c["position"] = QJsonArray{0, 0, 0}; }); },
       "camera.position", "must differ"},
      {[](QJsonObject& o) { setIn(o, "camera", [](QJsonObject& c) { c["position"] = QJsonArray{1e300, 0, 0}; }); },
       "camera.position", "within"},
      {[](QJsonObject& o) { setSide(o, 0, [](QJsonObject& s) { s["threads"] = 100000; }); },
       "sides[0].threads", "within 0..256"},
      {[](QJsonObject& o) { setSide(o, 1, [](QJsonObject& s) { s["threads"] = -1; }); },
       "sides[1].threads", "within 0..256"},
      {[](QJsonObject& o) { setSide(o, 0, [](QJsonObject& s) { s["threads"] = 2.5; }); },
       "sides[0].threads", "whole number"},
      {[](QJsonObject& o) { setSide(o, 0, [](QJsonObject& s) { s["stepVoxels"] = 1e9; }); },
       "sides[0].stepVoxels", "within 0..64"},
      {[](QJsonObject& o) { setSide(o, 0, [](QJsonObject& s) { s["interactiveStepFactor"] = 0; }); },
       "sides[0].interactiveStepFactor", "within 1..16"},
      {[](QJsonObject& o) {
         setSide(o, 1, [](QJsonObject& s) { setIn(s, "shading", [](QJsonObject& sh) { sh["specularPower"] = 1e6; }); });
       },
       "sides[1].shading.specularPower", "within 0..128"},
      {[](QJsonObject& o) { o["dicomSeries"] = -1; }, "dicomSeries", "within 0..10000"},
      {[](QJsonObject& o) { setIn(o, "plane", [](QJsonObject& p) { p["offset"] = 1e300; }); },
       "plane.offset", "within"},
  };
  for (const Bad& b : bad) {
    const QByteArray json = withMember(b.edit);
    const Session before = state;
    INFO(b.field);
    CHECK_FALSE(sessionFromJson(json, state, error));
    CHECK_THAT(error.toStdString(), Contains(std::string("\"") + b.field + "\"") && Contains(b.why));
    CHECK(state.camera.parallelScale == before.camera.parallelScale); // unchanged
    CHECK(state.sides[0].threads == before.sides[0].threads);
  }
}

namespace {
QJsonArray rampPoints(int n, int width) {
  QJsonArray points;
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    points.append(width == 4 ? QJsonArray{100.0 * f, f, 1 - f, 0.5} : QJsonArray{100.0 * f, f});
  }
  return points;
}
} // namespace

TEST_CASE("transfer functions with many points are built in one pass or refused", "[app][limits][transfer]") {
  QJsonObject json{{"range", "absolute"},
                   {"color", rampPoints(TransferFunction::kMaxPoints, 4)},
                   {"opacity", rampPoints(TransferFunction::kMaxPoints, 2)}};
  TransferFunction tf;
  QString error;
  REQUIRE(TransferFunction::fromJson(json, 0, 100, tf, error));
  CHECK(tf.color().size() == TransferFunction::kMaxPoints);
  CHECK(tf.opacity().size() == TransferFunction::kMaxPoints);
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  tf.toVtk(color, opacity); // one pass: VTK's AddPoint per point sorts each time (hours here)
  CHECK(opacity->GetSize() == static_cast<int>(TransferFunction::kMaxPoints));
  CHECK(color->GetSize() == static_cast<int>(TransferFunction::kMaxVtkColorNodes));
  CHECK_THAT(opacity->GetValue(25.0), Catch::Matchers::WithinAbs(0.25, 1e-6));
  double rgb[3];
  color->GetColor(25.0, rgb);
  CHECK_THAT(rgb[0], Catch::Matchers::WithinAbs(0.25, 1e-3));
  CHECK_THAT(rgb[1], Catch::Matchers::WithinAbs(0.75, 1e-3));

  // A million points: refused with the count, `out` unchanged.
  json["color"] = rampPoints(1000000, 4);
  const TransferFunction before = tf;
  CHECK_FALSE(TransferFunction::fromJson(json, 0, 100, tf, error));
  CHECK_THAT(error.toStdString(), Contains("\"color\" holds 1000000 points (at most 100000)"));
  CHECK(tf == before);
}

TEST_CASE("a preset with the most points allowed applies in one pass, one more is refused",
          "[app][limits][transfer][preset]") {
  // A relative preset (positions 0..1 of the volume's range) at the limit in all three lists:
  // colour r = f, g = 1 - f, opacity a = f, gradient opacity over magnitudes 0..100.
  const int n = static_cast<int>(kMaxPresetPoints);
  QJsonArray gradient;
  for (int i = 0; i < n; ++i) gradient.append(QJsonArray{100.0 * i / (n - 1), 0.5});
  QJsonObject json{{"id", "many"}, {"name", "many points"}, {"range", "relative"}};
  QJsonArray color, opacity;
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    color.append(QJsonArray{f, f, 1 - f, 0.5});
    opacity.append(QJsonArray{f, f});
  }
  json["color"] = color;
  json["opacity"] = opacity;
  json["gradientOpacity"] = gradient;
  const QByteArray bytes = QJsonDocument(json).toJson(QJsonDocument::Compact);
  TransferPreset preset;
  QString error;
  REQUIRE(parsePreset(bytes, preset, error));
  REQUIRE(preset.opacity.size() == kMaxPresetPoints);

  vtkNew<vtkVolumeProperty> property;
  applyPreset(preset, -1000.0, 3000.0, property); // before: 3 x 100 000 sorted insertions
  vtkPiecewiseFunction* a = property->GetScalarOpacity();
  vtkColorTransferFunction* c = property->GetRGBTransferFunction();
  vtkPiecewiseFunction* g = property->GetGradientOpacity();
  CHECK(a->GetSize() == n); // every opacity point, exactly
  CHECK(g->GetSize() == n);
  CHECK(c->GetSize() == static_cast<int>(kVtkColorTableNodes)); // colour sampled evenly
  double node[4];
  a->GetNodeValue(n / 2, node);
  CHECK(node[0] == -1000.0 + 4000.0 * (n / 2) / (n - 1)); // relative positions over the range
  CHECK(node[1] == static_cast<double>(n / 2) / (n - 1));
  CHECK_THAT(a->GetValue(0.0), Catch::Matchers::WithinAbs(0.25, 1e-9));  // 1000 / 4000
  CHECK_THAT(a->GetValue(2000.0), Catch::Matchers::WithinAbs(0.75, 1e-9));
  CHECK_THAT(g->GetValue(37.0), Catch::Matchers::WithinAbs(0.5, 1e-12));
  CHECK(property->GetDisableGradientOpacity() == 0);
  double rgb[3];
  c->GetColor(-1000.0, rgb);
  CHECK_THAT(rgb[0], Catch::Matchers::WithinAbs(0.0, 1e-9));
  CHECK_THAT(rgb[1], Catch::Matchers::WithinAbs(1.0, 1e-9));
  c->GetColor(1000.0, rgb); // halfway: the ramp is linear, so sampling it loses nothing
  CHECK_THAT(rgb[0], Catch::Matchers::WithinAbs(0.5, 1e-6));
  CHECK_THAT(rgb[1], Catch::Matchers::WithinAbs(0.5, 1e-6));
  CHECK_THAT(rgb[2], Catch::Matchers::WithinAbs(0.5, 1e-9));
  c->GetColor(3000.0, rgb);
  CHECK_THAT(rgb[0], Catch::Matchers::WithinAbs(1.0, 1e-9));

  // One point more in any list: refused with the list's name and the count, before any point
  // is built; the preset passed in is left as it was.
  for (const char* key : {"color", "opacity", "gradientOpacity"}) {
    INFO(key);
    QJsonObject over = json;
    QJsonArray list = over.value(key).toArray();
    list.append(QJsonArray(list.last().toArray()));
    over[key] = list;
    TransferPreset untouched = preset;
    CHECK_FALSE(parsePreset(QJsonDocument(over).toJson(QJsonDocument::Compact), untouched, error));
    CHECK_THAT(error.toStdString(), Contains(std::string("\"") + key + "\" holds 100001 points (at most 100000)"));
    CHECK(untouched.opacity.size() == kMaxPresetPoints);
  }
}

TEST_CASE("VTK's functions are filled sorted, one node per position, exactly up to the colour limit",
          "[app][limits][transfer]") {
  // Points made in code may come unsorted or twice at one position: VTK gets them sorted, the
  // last of equal positions kept (what AddPoint did).
  vtkNew<vtkPiecewiseFunction> a;
  fillVtkOpacity(a, {{30, 0.3}, {10, 0.1}, {20, 0.2}, {10, 0.15}});
  REQUIRE(a->GetSize() == 3);
  double node[4];
  a->GetNodeValue(0, node);
  CHECK(node[0] == 10.0);
  CHECK(node[1] == 0.15);
  a->GetNodeValue(2, node);
  CHECK(node[0] == 30.0);
  CHECK_THAT(a->GetValue(15.0), Catch::Matchers::WithinAbs(0.175, 1e-12));

  // Up to kExactVtkColorNodes colour points every node is VTK's exactly (not sampled).
  std::vector<ColorPoint> points;
  for (std::size_t i = 0; i < kExactVtkColorNodes; ++i) {
    const double x = static_cast<double>(i * i); // uneven spacing: a table would not hit it
    points.push_back({x, (i % 7) / 6.0, (i % 3) / 2.0, 0.25});
  }
  vtkNew<vtkColorTransferFunction> c;
  fillVtkColor(c, points);
  REQUIRE(c->GetSize() == static_cast<int>(kExactVtkColorNodes));
  double cn[6];
  for (std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{500}, kExactVtkColorNodes - 1}) {
    c->GetNodeValue(static_cast<int>(i), cn);
    CHECK(cn[0] == points[i].x);
    CHECK(cn[1] == points[i].r);
    CHECK(cn[2] == points[i].g);
  }
  // One more and it is sampled at kVtkColorTableNodes even positions over the same span, each
  // node on the piecewise-linear function of the points.
  points.push_back({points.back().x + 10.0, 1.0, 1.0, 1.0});
  fillVtkColor(c, points);
  REQUIRE(c->GetSize() == static_cast<int>(kVtkColorTableNodes));
  c->GetNodeValue(0, cn);
  CHECK(cn[0] == points.front().x);
  c->GetNodeValue(static_cast<int>(kVtkColorTableNodes) - 1, cn);
  CHECK_THAT(cn[0], Catch::Matchers::WithinRel(points.back().x, 1e-12));
  CHECK(cn[1] == 1.0);
  for (std::size_t k : {std::size_t{1}, std::size_t{977}, std::size_t{3000}}) {
    c->GetNodeValue(static_cast<int>(k), cn);
    std::size_t j = 0; // the segment [points[j], points[j + 1]] holding the node
    while (j + 2 < points.size() && points[j + 1].x <= cn[0]) ++j;
    const double t = (cn[0] - points[j].x) / (points[j + 1].x - points[j].x);
    INFO("node " << k << " at " << cn[0]);
    CHECK_THAT(cn[1], Catch::Matchers::WithinAbs(points[j].r + t * (points[j + 1].r - points[j].r), 1e-9));
  }
}
