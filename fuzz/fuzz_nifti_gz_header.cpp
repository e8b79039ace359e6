// libFuzzer harness: checkNiftiHeader on a file named volume.nii.gz, i.e. our check in front of
// vtkNIFTIImageReader (which does its own decompression with zlib) for compressed NIfTI: the
// header is read through gzread, damaged streams must be refused with a reason. The first byte
// chooses whether the rest is gzipped here or written as it is (FuzzGzip.h).
#include "FuzzFile.h"
#include "FuzzGzip.h"
#include "io/HeaderCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes = voxlab::fuzz::fileBytes(data, size);
  const std::string path = voxlab::fuzz::writeInput("volume.nii.gz", bytes.data(), bytes.size());
  const voxlab::HeaderCheck check = voxlab::checkNiftiHeader(path);
  if (!check.ok && check.reason.empty()) __builtin_trap(); // every refusal says why
  if (check.ok && check.bytes == 0) __builtin_trap();      // an accepted header promises voxels
  return 0;
}
