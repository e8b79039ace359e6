#include "io/HeaderFile.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>

namespace voxlab::header {
namespace fs = std::filesystem;

std::string regularFile(const std::string& path, std::uint64_t& size) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::string("cannot read it: ") + std::strerror(errno);
  if (S_ISREG(st.st_mode)) {
    size = static_cast<std::uint64_t>(st.st_size);
    return {};
  }
  const char* what = S_ISFIFO(st.st_mode)  ? "a FIFO"
                     : S_ISCHR(st.st_mode) ? "a character device"
                     : S_ISBLK(st.st_mode) ? "a block device"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                     : S_ISDIR(st.st_mode) ? "a folder"
                                           : "not a plain file";
  return std::string("not a regular file (") + what + ")";
}

bool readHead(const std::string& path, std::size_t maxBytes, std::string& text, bool& whole,
              std::string& error) {
  std::uint64_t size = 0;
  error = regularFile(path, size);
  if (!error.empty()) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open it for reading";
    return false;
  }
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(size, maxBytes));
  text.assign(n, '\0');
  in.read(text.data(), static_cast<std::streamsize>(n));
  text.resize(static_cast<std::size_t>(in.gcount()));
  whole = text.size() == size;
  return true;
}

bool splitLines(const std::string& text, bool stopAtBlank, bool (*stopAt)(const std::string&),
                Lines& out, std::string& error, std::size_t maxLineLength) {
  out = Lines();
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::size_t end = nl == std::string::npos ? text.size() : nl;
    if (end - pos > maxLineLength) {
      error = "header line " + std::to_string(out.lines.size() + 1) + " is longer than " +
              std::to_string(maxLineLength) + " characters";
      return false;
    }
    std::string line = text.substr(pos, end - pos);
    if (line.find('\0') != std::string::npos) {
      error = "header line " + std::to_string(out.lines.size() + 1) + " holds a NUL byte";
      return false;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (nl == std::string::npos) {
      out.cutMidLine = true;
      out.endOffset = text.size();
      out.lines.push_back(line);
      return true;
    }
    pos = nl + 1;
    out.endOffset = pos;
    if (stopAtBlank && line.empty()) {
      out.stopped = true;
      return true;
    }
    out.lines.push_back(line);
    if (out.lines.size() > kMaxLines) {
      error = "the header has more than " + std::to_string(kMaxLines) + " lines";
      return false;
    }
    if (stopAt && stopAt(line)) {
      out.stopped = true;
      return true;
    }
  }
  return true;
}

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool parseInteger(const std::string& text, long long& out) {
  const std::string t = trim(text);
  if (t.empty() || t.size() > 20) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(t.c_str(), &end, 10);
  return errno == 0 && end && *end == '\0';
}

bool parseIntegers(const std::string& text, std::vector<long long>& out, std::size_t maxCount) {
  out.clear();
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t b = text.find_first_not_of(" \t\r", pos);
    if (b == std::string::npos) break;
    const std::size_t e = std::min(text.find_first_of(" \t\r", b), text.size());
    long long v = 0;
    if (out.size() >= maxCount || !parseInteger(text.substr(b, e - b), v)) return false;
    out.push_back(v);
    pos = e;
  }
  return !out.empty();
}

std::string dataFileBeside(const std::string& headerPath, const std::string& name,
                           std::string& resolved, std::uint64_t& size) {
  const fs::path given(name);
  const std::string why = "data files must sit in the header's folder; copy '" + name +
                          "' next to the header and name it without a folder";
  if (given.is_absolute()) return "its data file '" + name + "' is an absolute path (" + why + ")";
  for (const auto& part : given) {
    if (part == "..") return "its data file '" + name + "' climbs out of the header's folder (" + why + ")";
  }
  std::error_code ec;
  const fs::path folder = fs::weakly_canonical(fs::absolute(fs::path(headerPath), ec).parent_path(), ec);
  const fs::path target = fs::weakly_canonical(folder / given, ec);
  if (ec) return "its data file '" + name + "' cannot be resolved";
  const std::string f = folder.string() + "/";
  if (target.string().compare(0, f.size(), f) != 0)
    return "its data file '" + name + "' links to " + target.string() +
           ", outside the header's folder (" + why + ")";
  resolved = target.string();
  const std::string regular = regularFile(resolved, size);
  if (!regular.empty()) return "its data file '" + name + "': " + regular;
  return {};
}

std::string bytesText(std::uint64_t bytes) { return std::to_string(bytes) + " bytes"; }

} // namespace voxlab::header
