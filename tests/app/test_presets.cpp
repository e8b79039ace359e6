#include "TransferPreset.h"

#include <catch2/catch.hpp>

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

using namespace voxlab;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

TEST_CASE("every built-in preset parses", "[app][presets]") {
  const auto& presets = builtinPresets();
  REQUIRE(presets.size() == 5);
  for (const char* id : {"ct-skin-bone", "ct-bone", "ct-soft-tissue", "mri", "grey-ramp"}) {
    INFO(id);
    const TransferPreset* p = findPreset(id);
    REQUIRE(p != nullptr);
    CHECK(p->color.size() >= 2);
    CHECK(p->opacity.size() >= 2);
  }
}

TEST_CASE("the default preset follows modality and value range", "[app][presets]") {
  CHECK(defaultPresetFor("CT", 0).id == "ct-skin-bone");
  CHECK(defaultPresetFor("", -1024).id == "ct-skin-bone");
  CHECK(defaultPresetFor("MR", 0).id == "mri");
  CHECK(defaultPresetFor("", 0).id == "grey-ramp");
}

TEST_CASE("relative presets stretch over the data range, absolute ones do not", "[app][presets]") {
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("grey-ramp"), 100.0, 300.0, property);
  double range[2];
  property->GetRGBTransferFunction()->GetRange(range);
  CHECK(range[0] == 100.0);
  CHECK(range[1] == 300.0);
  CHECK_THAT(property->GetScalarOpacity()->GetValue(200.0), WithinAbs(0.5, 1e-9));
  CHECK(property->GetShade() == 0);

  applyPreset(*findPreset("ct-bone"), 100.0, 300.0, property);
  property->GetRGBTransferFunction()->GetRange(range);
  CHECK(range[0] == -1024.0);
  CHECK(range[1] == 3071.0);
  CHECK(property->GetShade() == 1);
  CHECK_THAT(property->GetScalarOpacity()->GetValue(641.0), WithinAbs(0.72, 1e-9));
}

TEST_CASE("invalid preset JSON is refused with the reason", "[app][presets][errors]") {
  TransferPreset p;
  p.id = "unchanged";
  QString error;
  auto refuse = [&](const char* json, const char* reason) {
    INFO(json);
    CHECK_FALSE(parsePreset(QByteArray(json), p, error));
    CHECK_THAT(error.toStdString(), Contains(reason));
    CHECK(p.id == "unchanged"); // nothing half-written
  };
  refuse("{", "invalid JSON");
  refuse("[1, 2]", "JSON object");
  refuse(R"({"id": "a"})", "\"name\"");
  refuse(R"({"id": "a", "name": "A", "opacity": [[0, 0], [1, 1]]})", "missing \"color\"");
  refuse(R"({"id": "a", "name": "A", "color": [[0, 0, 0, 0], [1, 1, 1, 1]], "opacity": [[1, 0], [0, 1]]})",
         "must increase");
  refuse(R"({"id": "a", "name": "A", "color": [[0, 0, 0, 2], [1, 1, 1, 1]], "opacity": [[0, 0], [1, 1]]})",
         "within 0..1");
  refuse(R"({"id": "a", "name": "A", "color": [[0, 0, 0]], "opacity": [[0, 0]]})", "needs 4 numbers");
  refuse(R"({"id": "a", "name": "A", "range": "percent", "color": [[0, 0, 0, 0]], "opacity": [[0, 0]]})",
         "\"range\"");
}
