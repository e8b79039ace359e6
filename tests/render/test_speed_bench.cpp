// `voxlab bench speed`: what its rows hold (not how fast anything is: the bench never asserts
// and neither does this test on times). Needs an X server (ctest runs under Xvfb).
#include "SpeedBench.h"

#include <catch2/catch.hpp>

#include <QByteArray>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace voxlab;
using Catch::Matchers::Contains;

TEST_CASE("summarize gives median, min and max of the frames", "[bench][speed]") {
  const FrameTimes odd = summarize({5.0, 1.0, 3.0});
  CHECK(odd.median == 3.0);
  CHECK(odd.min == 1.0);
  CHECK(odd.max == 5.0);
  CHECK(odd.frames.size() == 3);
  CHECK(summarize({4.0, 1.0, 2.0, 10.0}).median == 3.0);
  CHECK(summarize({}).median == 0.0);
}

TEST_CASE("fixed-point's derived bytes follow VTK 9.1's allocations", "[bench][speed]") {
  // The head CT: 256x256x108 -> 64x64x27 blocks of 4^3, three uint16 each.
  const int ct[3] = {256, 256, 108};
  CHECK(fixedPointBytesPerVoxel(ct, false) == Approx(6.0 * 64 * 64 * 27 / (256.0 * 256 * 108)));
  CHECK(fixedPointBytesPerVoxel(ct, true) == Approx(3.0 + 6.0 * 64 * 64 * 27 / (256.0 * 256 * 108)));
  const int odd[3] = {5, 9, 1}; // (d - 1) / 4 + 1 blocks per axis: 2 x 3 x 1
  CHECK(fixedPointBytesPerVoxel(odd, false) == Approx(6.0 * 6 / 45.0));
}

TEST_CASE("bench speed rows: both sides at one step, every frame, our stats, JSON and Markdown", "[bench][speed][gl]") {
  const std::filesystem::path out = std::filesystem::path(VOXLAB_TEST_OUTPUT) / "speed";
  std::filesystem::remove_all(out);
  REQUIRE(runSpeedBench({"--scenes", "sparse", "--modes", "mip,shaded", "--frames", "3", "--size", "48x40", "--out",
                         out.string()}) == 0);
  QFile f(QString::fromStdString((out / "speed.json").string()));
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
  CHECK(root["width"].toInt() == 48);
  CHECK(root["height"].toInt() == 40);
  CHECK(root["machine"].toObject()["ceiling_ns_per_sample"].toDouble() > 0);
  const QJsonArray rows = root["rows"].toArray();
  REQUIRE(rows.size() == 2);
  const int dims[3] = {256, 256, 256};
  for (int i = 0; i < 2; ++i) {
    const QJsonObject row = rows[i].toObject();
    INFO(row["mode"].toString().toStdString());
    REQUIRE(row["ok"].toBool());
    CHECK(row["scene"].toString() == "sparse");
    CHECK(row["vtk_mapper"].toString() == "fixedpoint");
    CHECK(row["step_world"].toDouble() == Approx(0.5)); // half a voxel of spacing 1, both sides
    CHECK(row["ours"].toObject()["frames_ms"].toArray().size() == 3);
    CHECK(row["vtk"].toObject()["frames_ms"].toArray().size() == 3);
    const QJsonObject ours = row["ours"].toObject();
    CHECK(ours["min_ms"].toDouble() <= ours["median_ms"].toDouble());
    CHECK(ours["median_ms"].toDouble() <= ours["max_ms"].toDouble());
    CHECK(row["ours_stats"].toObject()["samples_stepped"].toDouble() > 0);
    CHECK(row["ours_derived_bytes_per_voxel"].toDouble() > 0);
    const bool shaded = row["mode"].toString() == "shaded";
    CHECK(row["vtk_derived_bytes_per_voxel_from_source"].toDouble() == Approx(fixedPointBytesPerVoxel(dims, shaded)));
  }
  std::ifstream md(out / "speed.md");
  std::stringstream text;
  text << md.rdbuf();
  CHECK_THAT(text.str(), Contains("| sparse | mip | fixedpoint mip | 0.5 (0.5 vx) |"));
  CHECK_THAT(text.str(), Contains("| sparse | shaded | fixedpoint composite | 0.5 (0.5 vx) |"));
  CHECK_THAT(text.str(), Contains("Machine: "));
}

TEST_CASE("bench speed refuses bad options with exit code 2", "[bench][speed]") {
  CHECK(runSpeedBench({"--frames", "0"}) == 2);
  CHECK(runSpeedBench({"--size", "12x512"}) == 2);
  CHECK(runSpeedBench({"--scenes", "nope"}) == 2);
  CHECK(runSpeedBench({"--modes", "slicer"}) == 2);
  CHECK(runSpeedBench({"--bogus"}) == 2);
}
