// libFuzzer harness: parsePreset, the function that parses a transfer-function preset's bytes.
#include "TransferPreset.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  voxlab::TransferPreset preset;
  QString error;
  const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
  if (!voxlab::parsePreset(json, preset, error) && error.isEmpty()) __builtin_trap();
  return 0;
}
