// The document: what a new volume, a preset and an edit do to the session being edited.
#include "Document.h"

#include <catch2/catch.hpp>

#include <vtkPiecewiseFunction.h>

#include <cmath>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

TEST_CASE("a new volume keeps the sides' choices but not the old data's values", "[app][document]") {
  Document doc;
  LoadResult first = loadVolume("generated:sphere:16");
  REQUIRE(first.ok);
  doc.setVolume(first.volume);
  CHECK(doc.session().source == "generated:sphere:16");
  CHECK(doc.session().tf(TransferChoice::Front).lo() == first.volume.info.range[0]);
  CHECK(doc.session().sides[1].mapper == "fixedpoint");

  Session s = doc.session();
  s.side(0).mode = core::RenderMode::Isosurface;
  s.side(0).front.isoValue = 0.3f;
  s.side(0).back.levoyBase = 0.2f;
  s.side(0).mapper = "voxlab";
  doc.setSession(s);
  REQUIRE(doc.technique(0).front.isoValue == 0.3f);

  LoadResult second = loadVolume("generated:ramp:16");
  REQUIRE(second.ok);
  doc.setVolume(second.volume);
  CHECK(doc.session().sides[0].mode == core::RenderMode::Isosurface); // the user's mode stays
  CHECK(doc.session().sides[0].mapper == "voxlab");
  CHECK(std::isnan(doc.session().sides[0].front.isoValue)); // a value of the previous data does not
  CHECK(std::isnan(doc.session().sides[0].back.levoyBase));
  CHECK(doc.session().source == "generated:ramp:16");
}

TEST_CASE("presets set the technique and an unknown one changes nothing", "[app][document]") {
  Document doc;
  LoadResult loaded = loadVolume("generated:sphere:16");
  REQUIRE(loaded.ok);
  doc.setVolume(loaded.volume);
  REQUIRE(doc.applyPreset("ct-mip"));
  CHECK(doc.presetId() == "ct-mip");
  CHECK(doc.session().sides[0].mode == core::RenderMode::Mip);
  CHECK(doc.session().sides[1].mode == core::RenderMode::Mip);
  CHECK(doc.session().sides[0].stepVoxels == 0.5);
  const Session before = doc.session();
  CHECK_FALSE(doc.applyPreset("no-such-preset"));
  CHECK(doc.presetId() == "ct-mip");
  CHECK(doc.session().sides[0] == before.sides[0]);
  // Edits reach the properties the view renders with.
  TransferFunction tf = doc.session().tf(TransferChoice::Front);
  const int i = tf.insertOpacity({0.5 * (tf.lo() + tf.hi()), 0.625});
  doc.setTransfer(TransferChoice::Front, tf);
  CHECK_THAT(doc.property(0)->GetScalarOpacity()->GetValue(tf.opacity()[static_cast<std::size_t>(i)].x),
             WithinAbs(0.625, 1e-9));
}
