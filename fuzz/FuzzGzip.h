#pragma once
// For harnesses whose file is gzip-compressed (.nii.gz, .inv3): the first input byte picks how
// the rest reaches the file. Odd: the rest is gzip-compressed here first, so mutations explore
// the format inside the stream (a mutated deflate stream is almost never valid). Even: the rest
// is written as it is, so the gzip layer itself (damaged streams, wrong magic, trailing bytes)
// is fuzzed too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <zlib.h>

namespace voxlab::fuzz {

inline std::vector<std::uint8_t> gzipBytes(const std::uint8_t* data, std::size_t size) {
  z_stream z{};
  // windowBits 15 + 16: a gzip wrapper, as gzip(1) and Python's gzip module write.
  if (deflateInit2(&z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) std::abort();
  std::vector<std::uint8_t> out(deflateBound(&z, static_cast<uLong>(size)) + 32);
  z.next_in = const_cast<Bytef*>(data);
  z.avail_in = static_cast<uInt>(size);
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  if (deflate(&z, Z_FINISH) != Z_STREAM_END) std::abort();
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

// The bytes the harness writes to its file, by the rule above (empty input: empty file).
inline std::vector<std::uint8_t> fileBytes(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {};
  if (data[0] & 1) return gzipBytes(data + 1, size - 1);
  return std::vector<std::uint8_t>(data + 1, data + size);
}

} // namespace voxlab::fuzz
