// The packet kernels' finest empty-space level (RayCaster::buildMicroLevel): the Chebyshev
// distances and the empty cubes ahead per octant that their jumps use, exact against brute
// force, and on thin shells, where the per-cell bits and the long jumps matter most, the image
// of the scalar integrators with few samples interpolated per contributing one.
#include <catch2/catch.hpp>

#include "core/ChebyshevDistance.h"
#include "core/ImageMetrics.h"
#include "core_test_helpers.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

using namespace voxlab::core;
using namespace voxlab::core::testing;

namespace {

// min over seen blocks of the Chebyshev distance, capped: the definition, by brute force.
std::vector<int> bruteDistance(const std::vector<std::uint8_t>& seen, int nx, int ny, int nz, int cap) {
  std::vector<int> out(seen.size(), cap);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        int best = cap;
        for (int c = 0; c < nz; ++c)
          for (int b = 0; b < ny; ++b)
            for (int a = 0; a < nx; ++a)
              if (seen[(static_cast<std::size_t>(c) * ny + b) * nx + a])
                best = std::min(best, std::max({std::abs(x - a), std::abs(y - b), std::abs(z - c)}));
        out[(static_cast<std::size_t>(z) * ny + y) * nx + x] = best;
      }
  return out;
}

// The side of the largest cube of unseen blocks with block (x, y, z) as its corner, reaching
// the octant's way on every axis (blocks past the grid unseen), capped: the definition, by brute
// force, growing the cube one shell at a time.
int bruteCube(const std::vector<std::uint8_t>& seen, int nx, int ny, int nz, int octant, int x, int y, int z, int cap) {
  const int sx = octant & 1 ? -1 : 1, sy = octant & 2 ? -1 : 1, sz = octant & 4 ? -1 : 1;
  auto isSeen = [&](int a, int b, int c) {
    return a >= 0 && b >= 0 && c >= 0 && a < nx && b < ny && c < nz && seen[(static_cast<std::size_t>(c) * ny + b) * nx + a] != 0;
  };
  int side = 0;
  while (side < cap) {
    bool clear = true; // the cube of side + 1
    for (int c = 0; c <= side && clear; ++c)
      for (int b = 0; b <= side && clear; ++b)
        for (int a = 0; a <= side && clear; ++a)
          if (isSeen(x + sx * a, y + sy * b, z + sz * c)) clear = false;
    if (!clear) break;
    ++side;
  }
  return side;
}

// A shell of radius 11 around the centre of a 40^3 volume, values 0 inside to 1000 outside
// over about two voxels: a thin band of each value, as bone edges are on a CT.
Grid<std::int16_t> shell() {
  return makeGrid<std::int16_t>(40, 40, 40, [](int x, int y, int z) {
    const double r = std::sqrt((x - 19.5) * (x - 19.5) + (y - 20.2) * (y - 20.2) + (z - 19.1) * (z - 19.1));
    return static_cast<std::int16_t>(std::lround(1000.0 * std::clamp((r - 10.0) / 2.0, 0.0, 1.0)));
  });
}

} // namespace

TEST_CASE("the 1D chessboard pass is exact", "[core][micro]") {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 24);
    std::vector<std::int32_t> g(n), out(n), s(n), t(n);
    for (auto& v : g) v = rng() % 3 == 0 ? 1000 : static_cast<std::int32_t>(rng() % 9); // 1000: nothing seen
    chebyshevPass(g.data(), out.data(), n, s.data(), t.data());
    for (int u = 0; u < n; ++u) {
      std::int32_t want = 1 << 30;
      for (int i = 0; i < n; ++i) want = std::min(want, std::max(std::abs(u - i), g[i]));
      INFO("trial " << trial << " n " << n << " u " << u);
      REQUIRE(out[u] == want);
    }
  }
}

TEST_CASE("Chebyshev distances match brute force", "[core][micro]") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 150; ++trial) {
    const int nx = 1 + static_cast<int>(rng() % 11), ny = 1 + static_cast<int>(rng() % 11), nz = 1 + static_cast<int>(rng() % 11);
    const int density = 1 + static_cast<int>(rng() % 60), cap = 1 + static_cast<int>(rng() % 12);
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(nx) * ny * nz);
    for (auto& v : seen) v = rng() % density == 0 ? 1 : 0;
    const std::vector<std::uint8_t> d = chebyshevDistance(seen, nx, ny, nz, cap);
    const std::vector<int> want = bruteDistance(seen, nx, ny, nz, cap);
    INFO(nx << "x" << ny << "x" << nz << " cap " << cap);
    REQUIRE(d.size() == want.size());
    for (std::size_t b = 0; b < d.size(); ++b) REQUIRE(static_cast<int>(d[b]) == want[b]);
  }
}

TEST_CASE("Chebyshev distances: a single block, none and all", "[core][micro]") {
  const int n = 9;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(n) * n * n, 0);
  CHECK(chebyshevDistance(seen, n, n, n, 5) == std::vector<std::uint8_t>(seen.size(), 5)); // nothing seen: the cap
  seen[(static_cast<std::size_t>(2) * n + 7) * n + 4] = 1; // (4, 7, 2)
  const std::vector<std::uint8_t> d = chebyshevDistance(seen, n, n, n, 64);
  CHECK(d[(static_cast<std::size_t>(2) * n + 7) * n + 4] == 0);
  CHECK(d[(static_cast<std::size_t>(8) * n + 0) * n + 0] == 7); // max(4, 7, 6)
  CHECK(d[(static_cast<std::size_t>(2) * n + 8) * n + 5] == 1);
  std::fill(seen.begin(), seen.end(), 1);
  CHECK(chebyshevDistance(seen, n, n, n, 5) == std::vector<std::uint8_t>(seen.size(), 0));
}

TEST_CASE("the empty cubes ahead match brute force in every octant", "[core][micro]") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 120; ++trial) {
    const int nx = 1 + static_cast<int>(rng() % 10), ny = 1 + static_cast<int>(rng() % 10), nz = 1 + static_cast<int>(rng() % 10);
    const int density = 1 + static_cast<int>(rng() % 40), cap = 1 + static_cast<int>(rng() % 14);
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(nx) * ny * nz);
    for (auto& v : seen) v = rng() % density == 0 ? 1 : 0;
    const std::vector<std::uint8_t> cubes = octantCubes(seen, nx, ny, nz, cap);
    REQUIRE(cubes.size() == seen.size() * 8);
    for (int o = 0; o < 8; ++o)
      for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
          for (int x = 0; x < nx; ++x) {
            const std::size_t b = (static_cast<std::size_t>(z) * ny + y) * nx + x;
            INFO(nx << "x" << ny << "x" << nz << " cap " << cap << " octant " << o << " block " << x << "," << y << "," << z);
            REQUIRE(static_cast<int>(cubes[o * seen.size() + b]) == bruteCube(seen, nx, ny, nz, o, x, y, z, cap));
          }
  }
  // One seen block at (4, 7, 2) of 9^3.
  const int n = 9;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(n) * n * n, 0);
  seen[(static_cast<std::size_t>(2) * n + 7) * n + 4] = 1;
  auto at = [&](const std::vector<std::uint8_t>& c, int o, int x, int y, int z) {
    return static_cast<int>(c[o * seen.size() + (static_cast<std::size_t>(z) * n + y) * n + x]);
  };
  const std::vector<std::uint8_t> cubes = octantCubes(seen, n, n, n, 255);
  CHECK(at(cubes, 0, 4, 7, 2) == 0);   // the seen block itself
  CHECK(at(cubes, 0, 0, 0, 0) == 7);   // rising from (0, 0, 0): side 8 would take in y = 7
  CHECK(at(cubes, 7, 8, 8, 8) == 6);   // falling from (8, 8, 8): side 7 would reach z = 2
  CHECK(at(cubes, 1, 3, 0, 0) == 255); // x falling from x = 3 never reaches x = 4: empty past the grid
  CHECK(at(cubes, 0, 5, 0, 0) == 255); // nor x rising from x = 5
  std::fill(seen.begin(), seen.end(), 0);
  CHECK(octantCubes(seen, n, n, n, 9) == std::vector<std::uint8_t>(seen.size() * 8, 9)); // nothing seen: the cap
}

TEST_CASE("on thin shells the micro level keeps the scalar image and interpolates only near the band", "[core][micro][packets]") {
  const Grid<std::int16_t> g = shell();
  const FrameGeometry view = rotatedView(g.dims, 64, 56);
  struct Scene {
    const char* name;
    RenderParams p;
  };
  RenderParams composite;
  composite.front.mode = RenderMode::Composite;
  composite.front.lighting.shade = true;
  // Only values within 40 of 500 are seen: a shell about a tenth of a voxel thick.
  composite.front.transfer = makeTable(0, 1000, 1001, [](double v) {
    return Rgba{0.9f, 0.7f, 0.5f, std::abs(v - 500.0) <= 40.0 ? 0.5f : 0.0f};
  });
  RenderParams levoy;
  levoy.front.mode = RenderMode::Levoy;
  levoy.front.lighting.shade = true;
  levoy.front.levoy.baseIntensity = 500.0f;
  levoy.front.levoy.radius = 60.0f;
  levoy.front.levoy.color = {0.9f, 0.8f, 0.6f, 0.8f};
  for (Scene s : {Scene{"composite", composite}, Scene{"levoy", levoy}}) {
    INFO(s.name);
    s.p.step = 0.37;
    RenderStats packetStats, scalarStats; // the scalar path counts nothing
    auto render = [&](bool simd, RenderStats& stats) {
      RayCaster rc;
      bind(rc, g);
      RenderParams p = s.p;
      p.simdKernels = simd;
      rc.prepare(p, view);
      REQUIRE(rc.usesPackets() == simd);
      std::vector<std::uint8_t> img(static_cast<std::size_t>(view.viewportWidth) * view.viewportHeight * 4, 0);
      rc.renderTile(0, 0, view.viewportWidth, view.viewportHeight, img.data(), view.viewportWidth, &stats);
      return img;
    };
    const auto packets = render(true, packetStats);
    const auto scalar = render(false, scalarStats);
    REQUIRE(coveredPixels(scalar) > 300);
    const ImageDifference d = compareImages(packets.data(), scalar.data(), packets.size() / 4, 4, 4);
    INFO("PSNR " << d.psnr << " dB, max channel difference " << d.maxAbsError << "; interpolated "
                 << packetStats.samplesInterpolated << ", contributing " << packetStats.samplesContributing);
    CHECK(d.psnr >= 45.0);
    // A packet lane interpolates only where its cell's corner range reaches the band. On this
    // shell that is about 9-10 samples per contributing one; asking only the 2^3 blocks (the
    // level above) takes 16-19.
    CHECK(packetStats.samplesContributing > 500);
    CHECK(static_cast<double>(packetStats.samplesInterpolated) < 12.5 * static_cast<double>(packetStats.samplesContributing));
  }
}
