#include "MemoryBudget.h"

#include <atomic>
#include <cstdio>
#include <fstream>
#include <string>

namespace voxlab {
namespace {
std::atomic<std::uint64_t> testAvailable{0};
} // namespace

std::uint64_t bytesNeededFor(std::uint64_t rawBytes) {
  std::uint64_t derived = 0, total = 0;
  if (__builtin_mul_overflow(rawBytes, kRendererBytesPerRawByte, &derived) ||
      __builtin_add_overflow(rawBytes, derived, &total))
    return UINT64_MAX;
  return total;
}

std::uint64_t memoryAvailableBytes() {
  if (const std::uint64_t t = testAvailable.load()) return t;
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  for (int line = 0; line < 100 && in >> key >> kb; ++line) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return kb * 1024;
  }
  return 0;
}

void setMemoryAvailableForTesting(std::uint64_t bytes) { testAvailable.store(bytes); }

std::string gigabytes(std::uint64_t bytes) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f GB", static_cast<double>(bytes) / 1e9);
  return text;
}

std::string checkMemoryBudget(std::uint64_t rawBytes) {
  const std::uint64_t available = memoryAvailableBytes();
  const std::uint64_t needed = bytesNeededFor(rawBytes);
  if (available == 0 || needed <= available) return {};
  return "needs " + (needed == UINT64_MAX ? std::string("more than 18 EB") : gigabytes(needed)) +
         ", " + gigabytes(available) + " available (a " + gigabytes(rawBytes) +
         " volume and what the renderers derive from it)";
}

} // namespace voxlab
