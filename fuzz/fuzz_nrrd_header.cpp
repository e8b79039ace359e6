// libFuzzer harness: checkNrrdHeader, the check in front of VTK's reader, on a file named volume.nrrd.
#include "FuzzFile.h"
#include "io/HeaderCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = voxlab::fuzz::writeInput("volume.nrrd", data, size);
  const voxlab::HeaderCheck check = voxlab::checkNrrdHeader(path);
  if (!check.ok && check.reason.empty()) __builtin_trap(); // every refusal says why
  return 0;
}
