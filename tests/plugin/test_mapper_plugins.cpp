// Mapper plugins (issue 11, item 8): the built-ins come through the plugin interface, the example
// plugin loads from VOXLAB_PLUGIN_PATH and renders its analytic answer through `voxlab render`,
// and every kind of broken plugin is skipped with a message naming the file and the reason.
#include <catch2/catch.hpp>

#include "vtk/BuiltinMappers.h"
#include "vtk/MapperCatalog.h"
#include "vtk/PluginLoader.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkVolumeMapper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace fs = std::filesystem;
using namespace voxlab;

namespace {

struct Run {
  int exitCode = -1;
  std::string output; // stdout and stderr together
};

// Runs the voxlab binary with VOXLAB_PLUGIN_PATH set to `pluginPath` (unset when empty).
Run runVoxlab(const std::string& pluginPath, const std::string& args) {
  const std::string env = pluginPath.empty() ? "env -u VOXLAB_PLUGIN_PATH " : "env VOXLAB_PLUGIN_PATH='" + pluginPath + "' ";
  const std::string command = env + "'" VOXLAB_BINARY "' " + args + " 2>&1";
  Run r;
  FILE* p = popen(command.c_str(), "r");
  REQUIRE(p);
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), p)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string aipFolder() { return fs::path(AIP_PLUGIN).parent_path().string(); }

struct Grey {
  int width = 0, height = 0;
  std::vector<int> red; // rows bottom to top
  int at(int x, int y) const { return red[static_cast<std::size_t>(y) * width + x]; }
};

Grey readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  Grey g;
  int dims[3];
  image->GetDimensions(dims);
  g.width = dims[0];
  g.height = dims[1];
  const int comps = image->GetNumberOfScalarComponents();
  const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer());
  for (int i = 0; i < g.width * g.height; ++i) g.red.push_back(px[i * comps]);
  return g;
}

// A folder holding the broken plugins and a text file that only looks like a library.
std::string brokenPluginFolder() {
  const fs::path dir = fs::path(VOXLAB_TEST_OUTPUT) / "broken-plugins";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {BAD_NO_SYMBOL, BAD_WRONG_VERSION, BAD_DUPLICATE_ID}) {
    fs::copy_file(f, dir / fs::path(f).filename());
  }
  std::ofstream(dir / "not_a_library.so") << "plain text, not an ELF file\n";
  std::ofstream(dir / "README.txt") << "not a .so: never opened\n";
  return dir.string();
}

MapperRegistry withBuiltins() {
  MapperRegistry r;
  for (const voxlab_mapper_v1* d : builtinMappers()) REQUIRE(r.add(d, "built-in").empty());
  return r;
}

} // namespace

TEST_CASE("plugins: VoxLab's ray caster and VTK's mappers are registered through the plugin interface", "[plugin]") {
  const auto& catalog = mapperCatalog();
  REQUIRE(catalog.size() >= 4);
  const char* ids[] = {mapper_id::kVoxlab, mapper_id::kGpu, mapper_id::kFixedPoint, mapper_id::kSmart};
  for (int i = 0; i < 4; ++i) {
    INFO(ids[i]);
    CHECK(catalog[static_cast<std::size_t>(i)].id == ids[i]);
    CHECK(catalog[static_cast<std::size_t>(i)].origin == "built-in");
    REQUIRE(catalog[static_cast<std::size_t>(i)].plugin != nullptr);
    CHECK(catalog[static_cast<std::size_t>(i)].plugin->api_version == VOXLAB_MAPPER_PLUGIN_API_VERSION);
    CHECK(catalog[static_cast<std::size_t>(i)].create() != nullptr);
  }
  CHECK(findMapper(mapper_id::kVoxlab)->cutPlane);
  CHECK(findMapper(mapper_id::kVoxlab)->supports(core::RenderMode::Levoy));
  CHECK(findMapper(mapper_id::kGpu)->supports(core::RenderMode::Isosurface)); // VTK's ISOSURFACE_BLEND
  CHECK_FALSE(findMapper(mapper_id::kFixedPoint)->supports(core::RenderMode::Isosurface));
  CHECK_FALSE(findMapper(mapper_id::kFixedPoint)->cutPlane);
  CHECK(defaultMapper(0).id == mapper_id::kVoxlab);
  CHECK(defaultMapper(1).id == mapper_id::kFixedPoint);
}

TEST_CASE("plugins: The example plugin loads, describes itself and honours its settings", "[plugin]") {
  MapperRegistry r = withBuiltins();
  REQUIRE(loadMapperPlugin(r, AIP_PLUGIN) == "");
  const MapperEntry* aip = r.find("aip");
  REQUIRE(aip);
  CHECK(aip->origin == AIP_PLUGIN);
  CHECK(aip->label == "Average intensity (example plugin)");
  CHECK(aip->modes.empty());
  CHECK(aip->fallback == "average intensity");
  CHECK_FALSE(aip->cutPlane);
  REQUIRE(aip->settings.size() == 1);
  CHECK(aip->settings[0].key == "lower_fraction");
  vtkSmartPointer<vtkVolumeMapper> m = aip->create();
  REQUIRE(m);
  CHECK(m->GetReferenceCount() == 1); // the catalogue took the factory's reference, no leak
  CHECK(m->GetBlendMode() == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND);
  CHECK(aip->setSetting(m, "lower_fraction", 0.25));
  CHECK_FALSE(aip->setSetting(m, "lower_fraction", 1.5)); // out of its range
  CHECK_FALSE(aip->setSetting(m, "nope", 0.5));
  // Loading it again is refused by id, and the first stays.
  CHECK(loadMapperPlugin(r, AIP_PLUGIN).find("mapper id 'aip' is already taken (" AIP_PLUGIN ")") != std::string::npos);
  CHECK(r.entries().size() == 5);
}

TEST_CASE("plugins: Broken plugins are skipped with the file and the reason", "[plugin]") {
  MapperRegistry r = withBuiltins();
  const std::string dir = brokenPluginFolder();
  const std::vector<PluginProblem> problems =
      loadMapperPlugins(r, {{dir, true}, {"/nonexistent/voxlab-plugins", true}, {"/nonexistent/install", false}});
  REQUIRE(problems.size() == 5); // README.txt is not a .so: never opened
  auto expect = [&](std::size_t i, const std::string& file, const std::string& reason) {
    INFO(problems[i].message());
    CHECK(problems[i].file == file);
    CHECK(problems[i].reason.find(reason) != std::string::npos);
    CHECK(problems[i].message() == "mapper plugin " + file + " skipped: " + problems[i].reason);
  };
  expect(0, dir + "/bad_duplicate_id.so", "mapper id 'voxlab' is already taken (built-in)");
  expect(1, dir + "/bad_no_symbol.so", "it has no function voxlab_mapper_plugin_v1");
  expect(2, dir + "/bad_wrong_version.so",
         "it was built for mapper plugin API version 99; this VoxLab reads version 1");
  expect(3, dir + "/not_a_library.so", "cannot load it as a shared library (");
  expect(4, "/nonexistent/voxlab-plugins", "it does not exist (from VOXLAB_PLUGIN_PATH)");
  REQUIRE(r.entries().size() == 4); // nothing added, nothing replaced
  CHECK(r.find(mapper_id::kVoxlab)->origin == "built-in");
  CHECK(r.find(mapper_id::kVoxlab)->label == "VoxLab CPU ray caster");
}

TEST_CASE("plugins: VOXLAB_PLUGIN_PATH puts the example's id into the catalogue of the command line", "[plugin][cli]") {
  const Run without = runVoxlab("", "mappers");
  REQUIRE(without.exitCode == 0);
  CHECK(without.output.find("aip ") == std::string::npos);
  CHECK(without.output.find("fixedpoint ") != std::string::npos);
  const Run with = runVoxlab(aipFolder(), "mappers");
  INFO(with.output);
  REQUIRE(with.exitCode == 0);
  CHECK(with.output.find("aip          Average intensity (example plugin)") != std::string::npos);
  CHECK(with.output.find("from: " AIP_PLUGIN) != std::string::npos);
  CHECK(with.output.find("setting lower_fraction = 0 (0 to 1)") != std::string::npos);
  CHECK(with.output.find("skipped") == std::string::npos);
  const Run bad = runVoxlab(aipFolder(), "render --input generated:ramp:8 --mapper aip --setting lower_fraction=2 --out x.png");
  CHECK(bad.exitCode == 2);
  CHECK(bad.output.find("--setting lower_fraction must be within 0 and 1") != std::string::npos);
}

TEST_CASE("plugins: voxlab render --mapper aip draws the average of a linear ramp along each ray", "[plugin][cli][gl]") {
  // generated:ramp is f = (x + 1) / 2 over x in [-1, 1]; the grey-ramp preset maps [0, 1] to
  // black..white. Trilinear values of a linear field are exact and midpoint samples average a
  // linear function exactly, so a ray that enters and leaves through the two faces normal to
  // the view shows f at the middle of its segment.
  const std::string out = std::string(VOXLAB_TEST_OUTPUT) + "/plugin_aip";
  const std::string common = " --input generated:ramp:33 --mapper aip --size 161x121 --frames 0 --preset grey-ramp";
  SECTION("looking down z: grey rises linearly left to right, mirror pixels sum to white") {
    const Run r = runVoxlab(aipFolder(), "render" + common + " --out " + out + "_z.png");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(r.output.find("mapper aip (average intensity, it has no composite mode)") != std::string::npos);
    const Grey g = readPng(out + "_z.png");
    REQUIRE(g.width == 161);
    const int cx = 80, cy = 60;
    // The middle of the view is the volume's centre, where f = 0.5.
    CHECK(std::abs(g.at(cx, cy) - 127.5) <= 1.5);
    // Within the back face's footprint (a third of the way out is well inside it) the segment
    // midpoints lie in the plane z = 0, which projects affinely: f(-x) + f(x) = 1, equal steps
    // give equal grey steps, and every row agrees.
    const int reach = 22;
    const double slope = (g.at(cx + reach, cy) - g.at(cx - reach, cy)) / (2.0 * reach);
    CHECK(slope > 1.0);
    for (int d = 1; d <= reach; ++d) {
      INFO("d = " << d);
      CHECK(std::abs(g.at(cx - d, cy) + g.at(cx + d, cy) - 255) <= 2);
      CHECK(std::abs(g.at(cx + d, cy) - (127.5 + slope * d)) <= 2.0);
      CHECK(std::abs(g.at(cx + d, cy + reach / 2) - g.at(cx + d, cy)) <= 1);
    }
    // Outside the volume the background stays (the renderer's dark grey, not an AIP value).
    CHECK(g.at(1, 1) < 40);
  }
  SECTION("looking down x: every ray through both x faces averages to mid-grey") {
    const Run r = runVoxlab(aipFolder(), "render" + common + " --azimuth 90 --out " + out + "_x.png");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const Grey g = readPng(out + "_x.png");
    for (int y = 60 - 20; y <= 60 + 20; y += 4) {
      for (int x = 80 - 20; x <= 80 + 20; x += 4) {
        INFO("pixel " << x << ", " << y);
        CHECK(std::abs(g.at(x, y) - 127.5) <= 1.5);
      }
    }
  }
}

TEST_CASE("plugins: The command line reports broken plugins on stderr and renders with the rest", "[plugin][cli][gl]") {
  const std::string dir = brokenPluginFolder();
  const std::string out = std::string(VOXLAB_TEST_OUTPUT) + "/plugin_broken.png";
  const Run r = runVoxlab(dir, "render --input generated:sphere:16 --mapper voxlab --size 64x48 --frames 0 --out " + out);
  INFO(r.output);
  CHECK(r.exitCode == 0);
  for (const char* reason : {"bad_duplicate_id.so skipped: mapper id 'voxlab' is already taken (built-in)",
                             "bad_no_symbol.so skipped: it has no function voxlab_mapper_plugin_v1",
                             "bad_wrong_version.so skipped: it was built for mapper plugin API version 99",
                             "not_a_library.so skipped: cannot load it as a shared library ("}) {
    CHECK(r.output.find("voxlab: mapper plugin " + dir + "/" + reason) != std::string::npos);
  }
  CHECK(r.output.find("mapper voxlab (composite)") != std::string::npos);
  CHECK(fs::exists(out));
  // A plugin whose factory returns nothing is refused when chosen, with its name.
  const Run none = runVoxlab(fs::path(BAD_NULL_FACTORY).string(),
                          "render --input generated:sphere:16 --mapper null-factory --size 64x48 --frames 0 --out " + out);
  CHECK(none.exitCode != 0);
  CHECK(none.output.find("mapper 'null-factory' (" BAD_NULL_FACTORY ") made no mapper") != std::string::npos);
}

TEST_CASE("plugins: VTK's GPU mapper draws the isosurface the catalogue says it has", "[plugin][cli][gl]") {
  // Its ISOSURFACE_BLEND reads the property's iso-surface values; without one it drew a blank
  // frame, so the scene gives it the value our mapper uses. Both sides must then cover the same
  // disc of the sphere distance field (the background is the renderer's dark grey).
  REQUIRE(findMapper(mapper_id::kGpu)->supports(core::RenderMode::Isosurface));
  auto litPixels = [](const std::string& mapper) {
    const std::string out = std::string(VOXLAB_TEST_OUTPUT) + "/plugin_iso_" + mapper + ".png";
    const Run r = runVoxlab("", "render --input generated:sphere:32 --mapper " + mapper +
                                    " --mode iso --size 96x96 --frames 0 --out " + out);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    REQUIRE(r.output.find("mapper " + mapper + " (iso)") != std::string::npos);
    const Grey g = readPng(out);
    return static_cast<double>(std::count_if(g.red.begin(), g.red.end(), [](int v) { return v > 45; }));
  };
  const double gpu = litPixels(mapper_id::kGpu), ours = litPixels(mapper_id::kVoxlab);
  INFO("lit pixels: gpu " << gpu << ", voxlab " << ours);
  CHECK(ours > 0.2 * 96 * 96);
  CHECK(std::fabs(gpu - ours) < 0.1 * ours);
}

TEST_CASE("plugins: The window takes a plugin's mapper from the command line and shows its frame", "[plugin][ui][gl]") {
  // The viewer validates --left against the same catalogue its pickers list; --screenshot
  // renders the view once and quits. Single view: the image is the AIP of the ramp.
  const std::string out = std::string(VOXLAB_TEST_OUTPUT) + "/plugin_window.png";
  fs::remove(out);
  const Run r = runVoxlab(aipFolder(), "generated:ramp:33 --left aip --single --preset grey-ramp --screenshot " + out);
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  CHECK(r.output.find("left aip") != std::string::npos);
  const Grey g = readPng(out);
  REQUIRE(g.width > 100);
  const int cx = g.width / 2, cy = g.height / 2;
  CHECK(std::abs(g.at(cx, cy) - 127.5) <= 3.0); // f = 0.5 at the centre, give or take one pixel's step
  for (int d = 4; d <= g.width / 8; d += 4) {
    INFO("d = " << d);
    CHECK(std::abs(g.at(cx - d, cy) + g.at(cx + d, cy) - 255) <= 6);
  }
  // Without the plugin the same command line is refused with the known ids.
  const Run refused = runVoxlab("", "generated:ramp:33 --left aip --single --screenshot " + out);
  CHECK(refused.exitCode == 2);
  CHECK(refused.output.find("--left: unknown mapper 'aip'") != std::string::npos);
}
