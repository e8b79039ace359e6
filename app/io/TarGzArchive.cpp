#include "io/TarGzArchive.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>
#include <numeric>
#include <sys/stat.h>

#include <zlib.h>

namespace voxlab {

namespace {

constexpr std::size_t kBlock = 512;
// Large enough that progress callbacks and gzread overhead stay negligible.
constexpr std::size_t kChunk = 1 << 20;
constexpr std::uint64_t kMinGzBuffer = 8 * 1024;
constexpr std::uint64_t kMaxGzBuffer = 256 * 1024;
// Deflate cannot expand a stream by more than about 1032:1; anything claiming more is a lie.
constexpr std::uint64_t kMaxDeflateRatio = 1032;
// Metadata members (GNU long names, pax headers) are a few hundred bytes.
constexpr std::uint64_t kMaxMetaBytes = 1 << 20;

// Closes the gzFile on every exit path.
struct GzFile {
  gzFile f = nullptr;
  ~GzFile() {
    if (f) gzclose(f);
  }
};

std::string field(const char* p, std::size_t n) {
  return std::string(p, strnlen(p, n));
}

// Tar numbers are octal text padded with spaces/NULs; GNU tar switches to base-256
// (high bit of the first byte set) for sizes of 8 GiB and more.
bool parseNumber(const unsigned char* p, std::size_t n, std::uint64_t& out) {
  out = 0;
  if (p[0] & 0x80) {
    if (p[0] != 0x80 || (n > 9 && std::any_of(p + 1, p + n - 8, [](unsigned char c) { return c; })))
      return false; // negative or beyond 64 bits
    for (std::size_t i = n - 8; i < n; ++i) out = (out << 8) | p[i];
    return true;
  }
  std::size_t i = 0;
  while (i < n && p[i] == ' ') ++i;
  bool any = false;
  for (; i < n && p[i] >= '0' && p[i] <= '7'; ++i) {
    if (out >> 61) return false;
    out = out * 8 + (p[i] - '0');
    any = true;
  }
  for (; i < n; ++i)
    if (p[i] != ' ' && p[i] != '\0') return false;
  return any;
}

bool checksumOk(const unsigned char* h) {
  std::uint64_t stored = 0;
  if (!parseNumber(h + 148, 8, stored)) return false;
  // The checksum field itself counts as eight spaces (summed in runs: no per-byte branch).
  const std::uint64_t sum = std::accumulate(h, h + 148, std::uint64_t{0}) + 8u * ' ' +
                            std::accumulate(h + 156, h + kBlock, std::uint64_t{0});
  return sum == stored;
}

// pax extended headers are "<len> key=value\n" records; only path and size matter here.
void parsePax(const std::vector<char>& data, std::string& path, std::uint64_t& size,
              bool& hasSize) {
  std::size_t pos = 0;
  while (pos < data.size()) {
    std::size_t space = pos;
    std::size_t len = 0;
    while (space < data.size() && data[space] >= '0' && data[space] <= '9')
      len = len * 10 + static_cast<std::size_t>(data[space++] - '0');
    if (space >= data.size() || data[space] != ' ' || len == 0 || pos + len > data.size()) return;
    std::string record(data.data() + space + 1, pos + len - space - 1);
    if (!record.empty() && record.back() == '\n') record.pop_back();
    const std::size_t eq = record.find('=');
    if (eq != std::string::npos) {
      const std::string key = record.substr(0, eq);
      if (key == "path") path = record.substr(eq + 1);
      if (key == "size") {
        size = std::strtoull(record.c_str() + eq + 1, nullptr, 10);
        hasSize = true;
      }
    }
    pos += len;
  }
}

} // namespace

bool TarGzArchive::read(const std::string& path, const std::function<bool(const TarEntry&)>& wanted,
                        const std::function<bool(double)>& progress) {
  entries_.clear();
  contents_.clear();
  kept_.clear();
  error_.clear();
  cancelled_ = false;

  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    error_ = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  if (!S_ISREG(st.st_mode)) { // a FIFO or device would block or never end
    error_ = "cannot open " + path + ": not a regular file";
    return false;
  }
  const double compressedSize = st.st_size > 0 ? static_cast<double>(st.st_size) : 1.0;
  const std::uint64_t maxExpanded =
      (static_cast<std::uint64_t>(st.st_size) + kBlock) * kMaxDeflateRatio;
  GzFile gz;
  gz.f = gzopen(path.c_str(), "rb");
  if (!gz.f) {
    error_ = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  // zlib keeps an input buffer of this size and an output buffer twice as large; a small archive
  // (most fuzzed inputs, a test's project) needs no more than its own size of either.
  gzbuffer(gz.f, static_cast<unsigned>(std::clamp<std::uint64_t>(
                     static_cast<std::uint64_t>(st.st_size), kMinGzBuffer, kMaxGzBuffer)));
  // gzread passes non-gzip files through unchanged, so this must be rejected explicitly.
  if (gzdirect(gz.f)) {
    error_ = "not a gzip-compressed file";
    return false;
  }

  // Reads exactly n bytes; distinguishes a short stream from corrupt compressed data.
  auto readFully = [&](char* dst, std::size_t n) -> bool {
    while (n > 0) {
      const unsigned ask = static_cast<unsigned>(std::min<std::size_t>(n, kChunk));
      const int got = gzread(gz.f, dst, ask);
      if (got <= 0) {
        int errnum = Z_OK;
        const char* msg = gzerror(gz.f, &errnum);
        if (got < 0 && errnum != Z_BUF_ERROR)
          error_ = std::string("corrupt archive: ") + (msg ? msg : "read error");
        else
          error_ = "truncated archive";
        return false;
      }
      dst += got;
      n -= static_cast<std::size_t>(got);
    }
    return true;
  };
  auto report = [&]() -> bool {
    if (!progress) return true;
    const double f = static_cast<double>(gzoffset(gz.f)) / compressedSize;
    if (progress(std::min(1.0, std::max(0.0, f)))) return true;
    cancelled_ = true;
    error_ = "cancelled";
    return false;
  };
  // Reads (keep) or skips an entry body plus its padding to the next block.
  std::vector<char> scratch;
  // A kept body grows as its bytes actually arrive, so a header that lies about the size costs
  // no more memory than the data that is really there.
  auto body = [&](std::uint64_t size, std::vector<char>* keep) -> bool {
    // Skipped bytes go through a scratch buffer no larger than the biggest body skipped so far.
    if (!keep && scratch.size() < std::min<std::uint64_t>(size, kChunk))
      scratch.resize(static_cast<std::size_t>(std::min<std::uint64_t>(size, kChunk)));
    std::uint64_t done = 0;
    while (done < size) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(size - done, kChunk));
      if (keep) {
        try {
          keep->resize(static_cast<std::size_t>(done) + n);
        } catch (const std::bad_alloc&) {
          error_ = "entry of " + std::to_string(size) + " bytes does not fit in memory";
          return false;
        }
      }
      if (!readFully(keep ? keep->data() + done : scratch.data(), n)) return false;
      done += n;
      if (done < size && !report()) return false;
    }
    char pad[kBlock];
    const std::size_t rest = static_cast<std::size_t>((kBlock - size % kBlock) % kBlock);
    return readFully(pad, rest);
  };

  std::string longName; // from a GNU 'L' entry or a pax 'x' header, applies to the next entry
  std::uint64_t paxSize = 0;
  bool hasPaxSize = false;
  unsigned char h[kBlock];
  for (;;) {
    const int got = gzread(gz.f, h, kBlock);
    if (got == 0) {
      int errnum = Z_OK;
      gzerror(gz.f, &errnum);
      if (errnum == Z_BUF_ERROR || (entries_.empty() && longName.empty())) {
        error_ = entries_.empty() ? "empty or truncated archive" : "truncated archive";
        return false;
      }
      return true; // end of a complete gzip stream without the end-of-archive blocks
    }
    if (got < 0 || static_cast<std::size_t>(got) < kBlock) {
      int errnum = Z_OK;
      const char* msg = gzerror(gz.f, &errnum);
      error_ = (got < 0 && errnum != Z_BUF_ERROR) ? std::string("corrupt archive: ") + msg
                                                  : std::string("truncated archive");
      return false;
    }
    if (std::all_of(h, h + kBlock, [](unsigned char c) { return c == 0; })) return true;
    if (!checksumOk(h)) {
      error_ = "not a tar archive (bad header checksum)";
      return false;
    }
    std::uint64_t size = 0;
    if (!parseNumber(h + 124, 12, size)) {
      error_ = "bad entry size in tar header";
      return false;
    }
    const char type = static_cast<char>(h[156]);
    const char* raw = reinterpret_cast<const char*>(h);
    if (size > maxExpanded) {
      error_ = "a tar member claims " + std::to_string(size) + " bytes, more than this " +
               std::to_string(st.st_size) + "-byte archive can hold";
      return false;
    }
    if (type == 'L' || type == 'x') {
      if (size > kMaxMetaBytes) {
        error_ = "a tar name or pax header of " + std::to_string(size) + " bytes";
        return false;
      }
      std::vector<char> meta;
      if (!body(size, &meta)) return false;
      if (type == 'L') {
        longName = field(meta.data(), meta.size());
      } else {
        parsePax(meta, longName, paxSize, hasPaxSize);
      }
      continue;
    }
    if (hasPaxSize) size = paxSize;
    if (size > maxExpanded) {
      error_ = "a tar member claims " + std::to_string(size) + " bytes, more than this " +
               std::to_string(st.st_size) + "-byte archive can hold";
      return false;
    }
    TarEntry entry;
    entry.size = size;
    if (!longName.empty()) {
      entry.name = longName;
    } else {
      entry.name = field(raw, 100);
      // The prefix field exists only in POSIX ustar; GNU tar keeps timestamps there.
      if (std::memcmp(raw + 257, "ustar\0", 6) == 0 && raw[345] != '\0')
        entry.name = field(raw + 345, 155) + "/" + entry.name;
    }
    longName.clear();
    hasPaxSize = false;
    const bool regular = (type == '0' || type == '\0') && !entry.name.empty() &&
                         entry.name.back() != '/';
    const bool keep = regular && wanted && wanted(entry);
    if (keep && maxKept_ > 0 && size > maxKept_) {
      error_ = "member " + entry.name + " claims " + std::to_string(size) + " bytes where " +
               std::to_string(maxKept_) + " are expected";
      return false;
    }
    std::vector<char> data;
    // Links and devices have no body even if their size field is set.
    const std::uint64_t bodySize = (type == '1' || type == '2' || type == '3' || type == '4' ||
                                    type == '5' || type == '6') ? 0 : size;
    if (!body(bodySize, keep ? &data : nullptr)) return false;
    if (regular) {
      entries_.push_back(entry);
      contents_.push_back(std::move(data));
      kept_.push_back(keep);
    }
    if (!report()) return false;
  }
}

const std::vector<char>* TarGzArchive::find(const std::string& baseName) const {
  for (std::size_t i = entries_.size(); i-- > 0;) {
    const std::string& n = entries_[i].name;
    const bool match = n == baseName || (n.size() > baseName.size() &&
                                         n.compare(n.size() - baseName.size(), baseName.size(),
                                                   baseName) == 0 &&
                                         n[n.size() - baseName.size() - 1] == '/');
    if (match && kept_[i]) return &contents_[i];
  }
  return nullptr;
}

} // namespace voxlab
