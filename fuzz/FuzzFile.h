#pragma once
// For harnesses whose check reads a file: writes the input to a file with the given name in a
// temporary folder of this process (created once, removed at exit), so each run costs one small
// write. The folder is in /dev/shm when there is one (TMPDIR overrides): on a disk, truncating
// the file each run costs milliseconds (300 runs a second instead of thousands). VTK's own messages are silenced: a finding is a crash or a sanitizer report, not a line.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

#include <vtkObject.h>

namespace voxlab::fuzz {

inline const std::string& tempDir() {
  static const std::string dir = [] {
    vtkObject::GlobalWarningDisplayOff();
    const char* base = std::getenv("TMPDIR");
    const char* fallback = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    std::string pattern = std::string(base && *base ? base : fallback) + "/voxlab-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) std::abort();
    static std::string made = pattern;
    std::atexit([] { std::system(("rm -rf '" + made + "'").c_str()); });
    return pattern;
  }();
  return dir;
}

inline std::string writeInput(const char* name, const std::uint8_t* data, std::size_t size) {
  const std::string path = tempDir() + "/" + name;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

} // namespace voxlab::fuzz
