#pragma once
// Empty-space distances for the packet kernels' jumps: for every block of a 3D grid, its
// Chebyshev (L-infinity) distance in blocks to the nearest block that can be seen (0 where it
// can be seen itself). A ray whose block is at distance d >= 1 may move through the cube of
// d - 1 blocks on every side of its block without meeting anything it could see, which is
// usually far more than the face of any fixed block of a hierarchy.
//
// Exact and linear in the blocks: three 1D passes (x, y, z) of Meijster, Roerdink and
// Hesselink's distance transform (2000) in its chessboard form.
#include <cstdint>
#include <vector>

namespace voxlab::core {

// seen[(z * ny + y) * nx + x] != 0 marks the blocks that can be seen. Distances are capped at
// `cap`; where nothing can be seen anywhere, every block gets `cap`.
std::vector<std::uint8_t> chebyshevDistance(const std::vector<std::uint8_t>& seen, int nx, int ny, int nz,
                                            int cap);

// The empty cube ahead of every block, per direction octant: octant o (bit 0: x falls, bit 1: y
// falls, bit 2: z falls) gets, for each block, the side of the largest cube of blocks that cannot
// be seen with that block as its corner and extending the octant's way on every axis (0 where
// the block can be seen; blocks past the grid count as empty; capped at `cap` <= 255). A ray
// moving that way from inside the block crosses that cube before anything it could see, which
// for a ray leaving a surface behind it is far more than the Chebyshev cube around its block.
// Eight tables of nx ny nz bytes, octant o's at o * nx ny nz; 1 + the smallest of the seven
// neighbours ahead (the 3D form of the largest-square recurrence), one pass per octant.
std::vector<std::uint8_t> octantCubes(const std::vector<std::uint8_t>& seen, int nx, int ny, int nz, int cap);

// One 1D pass: out[u] = min over i of max(|u - i|, g[i]), for g[i] >= 0 (a large value where
// nothing is seen). `s` and `t` are scratch of at least n entries.
void chebyshevPass(const std::int32_t* g, std::int32_t* out, int n, std::int32_t* s, std::int32_t* t);

} // namespace voxlab::core
