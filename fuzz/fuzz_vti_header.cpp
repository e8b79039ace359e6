// libFuzzer harness: checkVtiHeader, the check in front of VTK's reader, on a file named volume.vti.
#include "FuzzFile.h"
#include "io/HeaderCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = voxlab::fuzz::writeInput("volume.vti", data, size);
  const voxlab::HeaderCheck check = voxlab::checkVtiHeader(path);
  if (!check.ok && check.reason.empty()) __builtin_trap(); // every refusal says why
  return 0;
}
