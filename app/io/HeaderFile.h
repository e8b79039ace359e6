#pragma once
// What every header check needs: a stat that refuses FIFOs, devices and links to them without
// opening anything, a bounded read of a header's first bytes, bounded line splitting, strict
// number parsing, and the rule that a header's data file lives in the header's own folder.
#include <cstdint>
#include <string>
#include <vector>

namespace voxlab::header {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024; // every text header we read is far smaller
constexpr std::size_t kMaxLineLength = 4096;
constexpr std::size_t kMaxLines = 1024;

// Empty when `path` (after following links) is a regular file; its size goes into `size`.
// Otherwise the reason: "not a regular file (a FIFO)". Never opens the file.
std::string regularFile(const std::string& path, std::uint64_t& size);

// Up to `maxBytes` from the start of a regular file; `whole` tells whether that is all of it.
bool readHead(const std::string& path, std::size_t maxBytes, std::string& text, bool& whole,
              std::string& error);

// Splits a header into lines; refuses NUL bytes, lines over kMaxLineLength, more than kMaxLines
// lines. `stopAt(line)` ends the header after that line (MetaImage's ElementDataFile). Sets
// `endOffset` to the byte after the last line used and `cutMidLine` when the text ended inside
// a line.
struct Lines {
  std::vector<std::string> lines;
  std::size_t endOffset = 0;
  bool cutMidLine = false;
  bool stopped = false; // stopAt or an empty line (with stopAtBlank) ended it
};
bool splitLines(const std::string& text, bool stopAtBlank, bool (*stopAt)(const std::string&),
                Lines& out, std::string& error, std::size_t maxLineLength = kMaxLineLength);

std::string trim(const std::string& s);
std::string lower(std::string s);
// Strict parses: the whole text must be the number.
bool parseInteger(const std::string& text, long long& out);
bool parseIntegers(const std::string& text, std::vector<long long>& out, std::size_t maxCount);

// Resolves a data file named in a header: relative to the header's folder and inside it (no
// absolute paths, no "..", no links out of it), and a regular file. Empty on success, with the
// path in `resolved`; otherwise the reason.
std::string dataFileBeside(const std::string& headerPath, const std::string& name,
                           std::string& resolved, std::uint64_t& size);

std::string bytesText(std::uint64_t bytes); // "4096 bytes"

} // namespace voxlab::header
