// The 1D transfer-function model the editor dock edits: ordering, clamping, VTK and JSON.
#include "TransferFunction.h"
#include "SideSettings.h"

#include <catch2/catch.hpp>

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <QJsonDocument>

using namespace voxlab;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {
template <typename P> bool sorted(const std::vector<P>& points) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!(points[i - 1].x < points[i].x)) return false;
  }
  return true;
}
} // namespace

TEST_CASE("inserting points keeps them ordered and clamped", "[app][tf]") {
  TransferFunction tf(0.0, 100.0);
  REQUIRE(tf.opacity().size() == 2);
  CHECK(tf.insertOpacity({50.0, 0.4}) == 1);
  CHECK(tf.insertOpacity({25.0, 0.2}) == 1);
  CHECK(tf.insertOpacity({75.0, 0.8}) == 3);
  CHECK(sorted(tf.opacity()));
  CHECK(tf.opacity().size() == 5);
  // Outside the range and beyond [0, 1]: clamped onto the end point, which it replaces.
  CHECK(tf.insertOpacity({250.0, 1.7}) == 4);
  CHECK(tf.opacity().size() == 5);
  CHECK(tf.opacity().back().x == 100.0);
  CHECK(tf.opacity().back().a == 1.0);
  CHECK(tf.insertColor({-5.0, -1.0, 0.5, 2.0}) == 0);
  CHECK(tf.color().front().x == 0.0);
  CHECK(tf.color().front().r == 0.0);
  CHECK(tf.color().front().g == 0.5);
  CHECK(tf.color().front().b == 1.0);
}

TEST_CASE("moving a point never passes its neighbours and deleting keeps one", "[app][tf]") {
  TransferFunction tf(0.0, 100.0);
  tf.insertOpacity({50.0, 0.5});
  REQUIRE(tf.moveOpacity(1, {90.0, 0.25}));
  CHECK(tf.opacity()[1].x == 90.0);
  CHECK(tf.opacity()[1].a == 0.25);
  REQUIRE(tf.moveOpacity(1, {150.0, 0.3})); // past the last point: stops just before it
  CHECK(tf.opacity()[1].x < 100.0);
  CHECK_THAT(tf.opacity()[1].x, WithinAbs(100.0, 1e-3));
  CHECK(sorted(tf.opacity()));
  REQUIRE(tf.moveOpacity(0, {-20.0, 0.1}));
  CHECK(tf.opacity()[0].x == 0.0);
  CHECK_FALSE(tf.moveOpacity(7, {1.0, 1.0}));
  CHECK(tf.removeOpacity(1));
  CHECK(tf.removeOpacity(0));
  CHECK_FALSE(tf.removeOpacity(0)); // the last one stays
  CHECK(tf.opacity().size() == 1);
  CHECK_FALSE(tf.removeColor(5));
}

TEST_CASE("to VTK and back keeps the function over the data range", "[app][tf]") {
  // ct-bone reaches from -1024 to 3071 HU; on data of -500..1500 the ends are sampled.
  const TransferFunction tf = TransferFunction::fromPreset(*findPreset("ct-bone"), -500.0, 1500.0);
  CHECK(tf.opacity().front().x == -500.0);
  CHECK(tf.opacity().back().x == 1500.0);
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  tf.toVtk(color, opacity);
  vtkNew<vtkVolumeProperty> reference;
  applyPreset(*findPreset("ct-bone"), -500.0, 1500.0, reference);
  for (double x : {-500.0, 0.0, 150.0, 400.0, 641.0, 1000.0, 1500.0}) {
    INFO("x = " << x);
    CHECK_THAT(opacity->GetValue(x), WithinAbs(reference->GetScalarOpacity()->GetValue(x), 1e-9));
    double a[3], b[3];
    color->GetColor(x, a);
    reference->GetRGBTransferFunction()->GetColor(x, b);
    CHECK_THAT(a[1], WithinAbs(b[1], 1e-9));
  }
  CHECK(TransferFunction::fromVtk(color, opacity, -500.0, 1500.0) == tf);
  // The model's own evaluation (used for drawing and new points) matches VTK's.
  for (double x : {-500.0, 37.0, 641.0, 1499.0}) {
    INFO("x = " << x);
    CHECK_THAT(tf.opacityAt(x), WithinAbs(opacity->GetValue(x), 1e-9));
    double rgb[3];
    color->GetColor(x, rgb);
    CHECK_THAT(tf.colorAt(x).r, WithinAbs(rgb[0], 1e-9));
    CHECK_THAT(tf.colorAt(x).b, WithinAbs(rgb[2], 1e-9));
  }
}

TEST_CASE("transfer functions round-trip through the preset JSON", "[app][tf]") {
  TransferFunction tf(0.0, 255.0);
  tf.insertColor({100.0, 0.9, 0.2, 0.1});
  tf.insertOpacity({128.0, 0.33});
  TransferFunction back;
  QString error;
  REQUIRE(TransferFunction::fromJson(tf.toJson(), 0.0, 255.0, back, error));
  CHECK(back == tf);

  const TransferFunction before = back;
  const QJsonObject broken = QJsonDocument::fromJson(R"({"color": [[0, 0, 0]], "opacity": [[0, 0]]})").object();
  CHECK_FALSE(TransferFunction::fromJson(broken, 0.0, 255.0, back, error));
  CHECK_THAT(error.toStdString(), Contains("4 numbers"));
  CHECK(back == before);
}

TEST_CASE("the Levoy triangle and the cut plane stay within what the mapper draws", "[app][tf]") {
  SideLook look;
  setLevoyApex(look, 5000.0, 0.0, 1000.0);
  CHECK(look.levoyBase == 1000.0f);
  setLevoyApex(look, 250.0, 0.0, 1000.0);
  CHECK(look.levoyBase == 250.0f);
  setLevoyRadius(look, 0.0);
  CHECK(look.levoyRadiusFraction > 0.0f);
  setLevoyRadius(look, 3.0);
  CHECK(look.levoyRadiusFraction == 1.0f);
  setLevoyColor(look, {2.0f, 0.5f, -1.0f}, 1.5);
  REQUIRE(look.levoyColor.has_value());
  CHECK(*look.levoyColor == Rgb{1.0f, 0.5f, 0.0f});
  CHECK(look.levoyOpacity == 1.0f);

  CutPlaneSettings plane;
  CHECK_FALSE(plane.setNormal(0, 0, 0));
  CHECK(plane.normal[2] == 1.0);
  REQUIRE(plane.setNormal(3, 4, 0));
  CHECK_THAT(plane.normal[0], WithinAbs(0.6, 1e-12));
  CHECK_THAT(plane.normal[1], WithinAbs(0.8, 1e-12));
}
