// libFuzzer harness: sessionFromJson, the function that parses a session file's bytes.
#include "Session.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  voxlab::Session session;
  QString error;
  const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
  if (!voxlab::sessionFromJson(json, session, error) && error.isEmpty()) __builtin_trap();
  return 0;
}
