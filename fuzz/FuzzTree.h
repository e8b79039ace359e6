#pragma once
// For the DICOM folder scan harness: a small folder tree decoded from the fuzz input, and its
// encoding (make_seeds.cpp writes seeds with it). The input is a list of entries, each one kind
// byte and, for files, a 2-byte little-endian length and that many bytes of content (cut at the
// end of the input):
//   kind % 5 == 0  a regular file "fN" in the current folder
//               1  a folder "dN", entered (entries follow inside it; at most kMaxDepth deep)
//               2  back up one folder
//               3  a symbolic link "lN" to the entry made before it (or dangling to "missing")
//               4  a FIFO "pN" (the scan must skip it, never open it)
// At most kMaxEntries entries are made. Names are generated, so no input can name a path
// outside the tree.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <filesystem>
#include <fstream>

namespace voxlab::fuzz {

constexpr std::size_t kMaxEntries = 48;
constexpr int kMaxDepth = 8; // deeper than the scan's own limit of 4, so that limit is reached

enum class TreeKind : std::uint8_t { File = 0, Folder = 1, Up = 2, Link = 3, Fifo = 4 };

// Makes the tree under `root` (which must exist and be empty); returns the number of entries.
inline std::size_t buildTree(const std::string& root, const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  std::vector<std::string> stack{root};
  std::string previous = "missing";
  std::size_t at = 0, made = 0;
  while (at < size && made < kMaxEntries) {
    const auto kind = static_cast<TreeKind>(data[at++] % 5);
    const std::string here = stack.back();
    const std::string n = std::to_string(made);
    std::error_code ec;
    switch (kind) {
    case TreeKind::File: {
      std::size_t len = 0;
      if (at + 2 <= size) len = data[at] | (static_cast<std::size_t>(data[at + 1]) << 8);
      at = std::min(size, at + 2);
      len = std::min(len, size - at);
      const std::string path = here + "/f" + n;
      std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + at),
                                                  static_cast<std::streamsize>(len));
      at += len;
      previous = path;
      break;
    }
    case TreeKind::Folder:
      if (static_cast<int>(stack.size()) > kMaxDepth) break;
      stack.push_back(here + "/d" + n);
      fs::create_directory(stack.back(), ec);
      previous = stack.back();
      break;
    case TreeKind::Up:
      if (stack.size() > 1) stack.pop_back();
      break;
    case TreeKind::Link:
      if (symlink(previous.c_str(), (here + "/l" + n).c_str()) != 0) previous = "missing";
      break;
    case TreeKind::Fifo:
      mkfifo((here + "/p" + n).c_str(), 0600);
      previous = here + "/p" + n; // a following link points at the FIFO
      break;
    }
    ++made;
  }
  return made;
}

// The encoding buildTree reads: helpers for writing seeds.
inline void addFile(std::vector<std::uint8_t>& out, const std::vector<char>& content) {
  const std::size_t len = std::min<std::size_t>(content.size(), 0xffff);
  out.push_back(static_cast<std::uint8_t>(TreeKind::File));
  out.push_back(static_cast<std::uint8_t>(len & 0xff));
  out.push_back(static_cast<std::uint8_t>(len >> 8));
  out.insert(out.end(), content.begin(), content.begin() + static_cast<std::ptrdiff_t>(len));
}
inline void addKind(std::vector<std::uint8_t>& out, TreeKind kind) {
  out.push_back(static_cast<std::uint8_t>(kind));
}

} // namespace voxlab::fuzz
