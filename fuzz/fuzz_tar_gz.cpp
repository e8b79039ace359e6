// libFuzzer harness: the tar + gzip archive reader of .inv3 projects, keeping every member.
#include "FuzzFile.h"
#include "io/TarGzArchive.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = voxlab::fuzz::writeInput("project.inv3", data, size);
  voxlab::TarGzArchive archive;
  archive.setMaxKeptBytes(1u << 20);
  const bool ok = archive.read(path, [](const voxlab::TarEntry&) { return true; });
  if (!ok && archive.error().empty()) __builtin_trap();
  if (ok && archive.contents().size() != archive.entries().size()) __builtin_trap();
  return 0;
}
