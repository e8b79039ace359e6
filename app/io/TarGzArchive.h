#pragma once
// Minimal reader for gzip-compressed tar archives (ustar / GNU tar, regular files only), enough
// for InVesalius .inv3 projects. zlib does the decompression.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace voxlab {

struct TarEntry {
  std::string name; // path inside the archive, e.g. "tmpocjcea/main.plist"
  std::uint64_t size = 0;
};

class TarGzArchive {
public:
  // Streams through the archive once. For each regular file, `wanted(entry)` decides whether its
  // bytes are kept; kept files end up in `contents` (same order as `entries`, empty when not
  // kept). `progress(fraction)` is called now and then and may return false to cancel.
  // Returns false with a reason in error() on a damaged, truncated or non-gzip file.
  bool read(const std::string& path, const std::function<bool(const TarEntry&)>& wanted,
            const std::function<bool(double)>& progress = {});

  const std::vector<TarEntry>& entries() const { return entries_; }
  const std::vector<std::vector<char>>& contents() const { return contents_; }
  // Contents of the entry whose name ends with "/" + baseName (or equals it); nullptr if absent.
  const std::vector<char>* find(const std::string& baseName) const;
  const std::string& error() const { return error_; }
  bool cancelled() const { return cancelled_; }
  // A kept member larger than this is refused before any of it is read (0: no limit beyond the
  // archive's own bound). Every member is also refused when it claims more bytes than the
  // compressed file could expand to (deflate's ratio is at most 1032:1).
  void setMaxKeptBytes(std::uint64_t bytes) { maxKept_ = bytes; }

private:
  std::vector<TarEntry> entries_;
  std::vector<std::vector<char>> contents_;
  std::vector<bool> kept_; // find() must not mistake a skipped (empty) entry for a kept one
  std::string error_;
  bool cancelled_ = false;
  std::uint64_t maxKept_ = 0;
};

} // namespace voxlab
