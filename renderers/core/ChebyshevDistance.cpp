#include "core/ChebyshevDistance.h"

#include <algorithm>
#include <cstdlib>

namespace voxlab::core {

namespace {
// Meijster et al.'s f and Sep for the chessboard distance: f(x, i) = max(|x - i|, g(i)), and
// Sep(i, u) (i < u) the last x at which i's function is still no greater than u's.
inline std::int32_t f(std::int32_t x, std::int32_t i, const std::int32_t* g) { return std::max(std::abs(x - i), g[i]); }
inline std::int32_t sep(std::int32_t i, std::int32_t u, const std::int32_t* g) {
  const std::int32_t mid = (i + u) / 2; // i, u >= 0
  return g[i] <= g[u] ? std::max(i + g[u], mid) : std::min(u - g[i], mid);
}
} // namespace

void chebyshevPass(const std::int32_t* g, std::int32_t* out, int n, std::int32_t* s, std::int32_t* t) {
  if (n <= 0) return;
  int q = 0;
  s[0] = 0;
  t[0] = 0;
  for (std::int32_t u = 1; u < n; ++u) {
    while (q >= 0 && f(t[q], s[q], g) > f(t[q], u, g)) --q;
    if (q < 0) {
      q = 0;
      s[0] = u;
    } else {
      const std::int32_t w = 1 + sep(s[q], u, g);
      if (w < n) {
        ++q;
        s[q] = u;
        t[q] = w;
      }
    }
  }
  for (std::int32_t u = n - 1; u >= 0; --u) {
    out[u] = f(u, s[q], g);
    if (u == t[q]) --q;
  }
}

std::vector<std::uint8_t> chebyshevDistance(const std::vector<std::uint8_t>& seen, int nx, int ny, int nz, int cap) {
  const std::size_t count = static_cast<std::size_t>(nx) * ny * nz;
  std::vector<std::uint8_t> out(count, static_cast<std::uint8_t>(cap));
  if (count == 0 || seen.size() < count) return out;
  // Far enough that no sum overflows and any real distance is smaller.
  const std::int32_t far = std::max({nx, ny, nz}) + cap + 1;
  std::vector<std::int32_t> d(count);
  for (std::size_t b = 0; b < count; ++b) d[b] = seen[b] ? 0 : far;
  // Columns are done 16 at a time, neighbours in memory, so the y and z passes read whole
  // cache lines.
  constexpr int kBatch = 16;
  const int longest = std::max({nx, ny, nz});
  std::vector<std::int32_t> in(static_cast<std::size_t>(longest) * kBatch), res(longest), s(longest), t(longest);
  // `count` columns of n blocks `stride` apart, column c starting at first(c); columns c and
  // c + 1 are neighbours in memory when `batched`.
  auto pass = [&](int n, std::size_t stride, std::size_t columns, bool batched, auto&& first) {
    const int batch = batched ? kBatch : 1;
    for (std::size_t c0 = 0; c0 < columns; c0 += batch) {
      const int m = static_cast<int>(std::min<std::size_t>(batch, columns - c0));
      const std::size_t base = first(c0);
      for (int i = 0; i < n; ++i)
        for (int c = 0; c < m; ++c) in[static_cast<std::size_t>(c) * n + i] = d[base + i * stride + c];
      for (int c = 0; c < m; ++c) {
        chebyshevPass(in.data() + static_cast<std::size_t>(c) * n, res.data(), n, s.data(), t.data());
        for (int i = 0; i < n; ++i) d[base + i * stride + c] = std::min(res[i], far);
      }
    }
  };
  const std::size_t sy = static_cast<std::size_t>(nx), sz = static_cast<std::size_t>(nx) * ny;
  // x: one row at a time; y and z: batches of neighbouring columns within a row of x (the
  // batch never crosses the end of a row).
  pass(nx, 1, static_cast<std::size_t>(ny) * nz, false, [&](std::size_t r) { return r * sy; });
  for (int z = 0; z < nz; ++z) pass(ny, sy, nx, true, [&](std::size_t x) { return z * sz + x; });
  for (int y = 0; y < ny; ++y) pass(nz, sz, nx, true, [&](std::size_t x) { return y * sy + x; });
  for (std::size_t b = 0; b < count; ++b) out[b] = static_cast<std::uint8_t>(std::min(d[b], static_cast<std::int32_t>(cap)));
  return out;
}

std::vector<std::uint8_t> octantCubes(const std::vector<std::uint8_t>& seen, int nx, int ny, int nz, int cap) {
  const std::size_t blocks = static_cast<std::size_t>(nx) * ny * nz;
  std::vector<std::uint8_t> out(blocks * 8);
  cap = std::clamp(cap, 0, 255);
  for (int o = 0; o < 8; ++o) {
    const int sx = o & 1 ? -1 : 1, sy = o & 2 ? -1 : 1, sz = o & 4 ? -1 : 1;
    std::uint8_t* r = out.data() + static_cast<std::size_t>(o) * blocks;
    auto ahead = [&](int x, int y, int z) -> int { // past the grid: empty as far as the cap
      if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) return cap;
      return r[(static_cast<std::size_t>(z) * ny + y) * nx + x];
    };
    for (int zi = 0; zi < nz; ++zi) { // blocks ahead first
      const int z = sz > 0 ? nz - 1 - zi : zi;
      for (int yi = 0; yi < ny; ++yi) {
        const int y = sy > 0 ? ny - 1 - yi : yi;
        for (int xi = 0; xi < nx; ++xi) {
          const int x = sx > 0 ? nx - 1 - xi : xi;
          const std::size_t b = (static_cast<std::size_t>(z) * ny + y) * nx + x;
          if (seen[b]) {
            r[b] = 0;
            continue;
          }
          int m = cap;
          for (int q = 1; q < 8; ++q) m = std::min(m, ahead(x + (q & 1 ? sx : 0), y + (q & 2 ? sy : 0), z + (q & 4 ? sz : 0)));
          r[b] = static_cast<std::uint8_t>(std::min(cap, m + 1));
        }
      }
    }
  }
  return out;
}

} // namespace voxlab::core
