#pragma once
// The memory budget: before a volume is allocated (a reader's output, generated:FIELD:N, a
// session's volume) the bytes it needs are compared with what the system has available, so a
// tiny file that claims a huge volume is refused with a message instead of the process being
// killed. Pure C++ (no Qt, no VTK).
#include <cstdint>
#include <string>

namespace voxlab {

// What the renderers derive from a volume, per byte of raw volume: the gradient bricks, brick
// min/max, VTK's own copies and textures. Measured peak RSS of a render is 2 to 28 times the
// raw bytes (issue 10); 6 is what the renderers are being brought to and what is checked.
constexpr std::uint64_t kRendererBytesPerRawByte = 6;

// Raw bytes plus what the renderers derive (saturating, never wraps).
std::uint64_t bytesNeededFor(std::uint64_t rawBytes);

// MemAvailable from /proc/meminfo in bytes; 0 when it cannot be read (then nothing is refused).
std::uint64_t memoryAvailableBytes();

// For tests: pretend this much is available (0 goes back to /proc/meminfo).
void setMemoryAvailableForTesting(std::uint64_t bytes);

// Empty when a volume of `rawBytes` fits; otherwise "needs 28.0 GB, 21.9 GB available".
std::string checkMemoryBudget(std::uint64_t rawBytes);

// "28.0 GB"
std::string gigabytes(std::uint64_t bytes);

} // namespace voxlab
