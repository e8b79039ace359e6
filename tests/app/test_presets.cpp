#include "TransferPreset.h"

#include <catch2/catch.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QStandardPaths>

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

using namespace voxlab;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

TEST_CASE("every built-in preset parses", "[app][presets]") {
  const auto& presets = builtinPresets();
  REQUIRE(presets.size() == 6);
  for (const char* id : {"ct-skin-bone", "ct-bone", "ct-soft-tissue", "mri", "grey-ramp", "ct-mip"}) {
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

TEST_CASE("presets carry the technique and round-trip through JSON", "[app][presets]") {
  const TransferPreset* mip = findPreset("ct-mip");
  REQUIRE(mip != nullptr);
  REQUIRE(mip->mode.has_value());
  CHECK(*mip->mode == core::RenderMode::Mip);
  CHECK(mip->stepVoxels == 0.5);
  REQUIRE(findPreset("mri") != nullptr);
  CHECK(findPreset("mri")->name == "MRI brain");
  CHECK_FALSE(findPreset("ct-skin-bone")->mode.has_value()); // keeps whatever mode the view has

  for (const auto& original : builtinPresets()) {
    INFO(original.id);
    TransferPreset back;
    QString error;
    REQUIRE(parsePresetObject(presetToJson(original), back, error));
    CHECK(back.id == original.id);
    CHECK(back.name == original.name);
    CHECK(back.color.size() == original.color.size());
    CHECK(back.opacity.size() == original.opacity.size());
    CHECK(back.opacity.back().a == original.opacity.back().a);
    CHECK(back.color[1].g == original.color[1].g);
    CHECK(back.shade == original.shade);
    CHECK(back.specular == original.specular);
    CHECK(back.mode == original.mode);
    CHECK(back.stepVoxels == original.stepVoxels);
  }
  TransferPreset p;
  QString error;
  CHECK_FALSE(parsePreset(R"({"id": "a", "name": "A", "color": [[0, 0, 0, 0]], "opacity": [[0, 0]],
                              "technique": {"mode": "raytrace"}})", p, error));
  CHECK_THAT(error.toStdString(), Contains("technique.mode"));
}

TEST_CASE("user presets are saved beside the built-ins and found by id", "[app][presets]") {
  QStandardPaths::setTestModeEnabled(true); // ~/.qttest, never the user's own folder
  QCoreApplication::setOrganizationName("VoxLabTests");
  QCoreApplication::setApplicationName("voxlab_app_tests");
  QDir(userPresetDir()).removeRecursively();
  TransferPreset p = *findPreset("grey-ramp");
  p.id = "my-bone";
  p.name = "My bone";
  p.mode = core::RenderMode::Isosurface;
  p.stepVoxels = 0.25;
  QString error;
  REQUIRE(saveUserPreset(p, error));
  CHECK(QFile::exists(userPresetDir() + "/my-bone.json"));
  const std::optional<TransferPreset> back = lookupPreset("my-bone");
  REQUIRE(back.has_value());
  CHECK(back->name == "My bone");
  CHECK(back->mode == core::RenderMode::Isosurface);
  CHECK(back->stepVoxels == 0.25);
  REQUIRE(userPresets().size() == 1);
  CHECK(lookupPreset("ct-bone").has_value()); // built-ins first
  CHECK_FALSE(lookupPreset("nobody").has_value());

  p.id = "ct-bone";
  CHECK_FALSE(saveUserPreset(p, error));
  CHECK_THAT(error.toStdString(), Contains("built-in"));
  p.id = "../escape";
  CHECK_FALSE(saveUserPreset(p, error));
  CHECK_THAT(error.toStdString(), Contains("letters, digits"));
  QDir(userPresetDir()).removeRecursively();
}
