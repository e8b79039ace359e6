// The document: what a new volume, a preset and an edit do to the session being edited.
#include "Document.h"

#include <catch2/catch.hpp>

#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>

#include <algorithm>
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

TEST_CASE("a crop box survives a new volume only where it still fits", "[app][document][crop]") {
  Document doc;
  LoadResult big = loadVolume("generated:sphere:32");
  REQUIRE(big.ok);
  doc.setVolume(big.volume);
  double b[6];
  doc.volumeBounds(b);
  // A fresh volume's box is the volume's bounds, not cropping.
  CHECK_FALSE(doc.session().crop.enabled);
  CHECK(std::equal(b, b + 6, doc.session().crop.bounds));
  CHECK_FALSE(doc.cropWasReset());

  LoadResult small = loadVolume("generated:sphere:16");
  REQUIRE(small.ok);
  double smallBounds[6];
  small.volume.image->GetBounds(smallBounds);
  REQUIRE(smallBounds[1] < b[1]);
  // A box inside the small volume is kept when the volume changes.
  Session s = doc.session();
  s.crop.enabled = true;
  const double inside[6] = {smallBounds[0], 0.5 * smallBounds[1], smallBounds[2], smallBounds[3], smallBounds[4], smallBounds[5]};
  std::copy(inside, inside + 6, s.crop.bounds);
  doc.setSession(s);
  CHECK(doc.technique(0).cropping);
  CHECK(doc.technique(1).croppingPlanes[1] == inside[1]);
  doc.setVolume(small.volume);
  CHECK_FALSE(doc.cropWasReset());
  CHECK(doc.session().crop.enabled);
  CHECK(std::equal(inside, inside + 6, doc.session().crop.bounds));

  // One reaching past the new volume is reset to its bounds, and the document says so.
  s = doc.session();
  s.crop.bounds[1] = smallBounds[1];
  doc.setSession(s);
  doc.setVolume(big.volume); // fits the big one: kept
  CHECK_FALSE(doc.cropWasReset());
  s = doc.session();
  s.crop.bounds[1] = b[1];
  doc.setSession(s);
  doc.setVolume(small.volume);
  CHECK(doc.cropWasReset());
  CHECK(doc.session().crop.enabled);
  CHECK(std::equal(smallBounds, smallBounds + 6, doc.session().crop.bounds));
  CHECK(doc.technique(0).croppingPlanes[1] == smallBounds[1]);
}
