// MetaImage (.mhd with a data file, .mha with the data after the header): NDims, DimSize,
// ElementType and channels are checked, then the data file's location and size.
#include "io/CheckedSize.h"
#include "io/HeaderCheck.h"
#include "io/HeaderFile.h"

#include <map>

namespace voxlab {
namespace {
using namespace header;

constexpr long long kMaxSlicePattern = 100000;
// metaio copies keys and string values into 255-byte buffers: a longer line overflows them
// (found by mutating a valid header: "*** buffer overflow detected ***", SIGABRT).
constexpr std::size_t kMaxMetaLine = 250;

long long elementBytes(const std::string& type) {
  static const std::map<std::string, long long> sizes = {
      {"MET_CHAR", 1},      {"MET_UCHAR", 1},      {"MET_SHORT", 2}, {"MET_USHORT", 2},
      {"MET_INT", 4},       {"MET_UINT", 4},       {"MET_LONG", 4},  {"MET_ULONG", 4},
      {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}, {"MET_FLOAT", 4}, {"MET_DOUBLE", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

bool isDataFileLine(const std::string& line) {
  return lower(trim(line.substr(0, line.find('=')))) == "elementdatafile";
}

// "quarter.%d 1 93 1" (or %03d): the slice files' names. Only one integer conversion is
// allowed; the pattern never reaches printf.
bool slicePattern(const std::string& value, std::vector<std::string>& names, std::string& error) {
  const std::size_t space = value.find(' ');
  const std::string pattern = value.substr(0, space);
  std::vector<long long> range;
  if (!parseIntegers(value.substr(space + 1), range, 3) || range.size() < 2) {
    error = "ElementDataFile '" + value + "' is neither a file name nor 'pattern first last step'";
    return false;
  }
  const long long first = range[0], last = range[1], step = range.size() > 2 ? range[2] : 1;
  const std::size_t pct = pattern.find('%');
  std::size_t conv = pct == std::string::npos ? pct : pattern.find_first_not_of("0123456789", pct + 1);
  if (pct == std::string::npos || conv == std::string::npos || pattern[conv] != 'd' ||
      pattern.find('%', conv) != std::string::npos || conv - pct > 3) {
    error = "ElementDataFile pattern '" + pattern + "' must hold exactly one %d";
    return false;
  }
  if (step <= 0 || last < first || first < -kMaxSlicePattern * 10 || last > kMaxSlicePattern * 10 ||
      (last - first) / step + 1 > kMaxSlicePattern) {
    error = "ElementDataFile slice range '" + value + "' is empty or longer than " +
            std::to_string(kMaxSlicePattern) + " files";
    return false;
  }
  const bool zeros = pattern[pct + 1] == '0';
  const std::size_t width = conv > pct + 1 ? std::stoul(pattern.substr(pct + 1, conv - pct - 1)) : 0;
  for (long long i = first; i <= last; i += step) {
    std::string n = std::to_string(i);
    if (n.size() < width) n.insert(0, width - n.size(), zeros ? '0' : ' ');
    names.push_back(pattern.substr(0, pct) + n + pattern.substr(conv + 1));
  }
  return true;
}
} // namespace

HeaderCheck checkMetaImageHeader(const std::string& path) {
  std::string text, error;
  bool whole = false;
  if (!readHead(path, kMaxHeaderBytes, text, whole, error)) return headerRefused(error);
  Lines lines;
  if (!splitLines(text, false, isDataFileLine, lines, error, kMaxMetaLine)) return headerRefused(error);
  if (!lines.stopped)
    return headerRefused(whole ? "the header has no ElementDataFile line"
                               : "no ElementDataFile line in the first " +
                                     std::to_string(kMaxHeaderBytes) + " bytes");
  std::map<std::string, std::string> keys;
  for (const std::string& line : lines.lines) {
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) keys[lower(trim(line.substr(0, eq)))] = trim(line.substr(eq + 1));
  }
  long long ndims = 0;
  if (!keys.count("ndims")) return headerRefused("the header has no NDims");
  if (!parseInteger(keys["ndims"], ndims) || ndims < 1 || ndims > 4)
    return headerRefused("NDims = " + keys["ndims"] + " (VoxLab reads 1 to 4 dimensions)");
  std::vector<long long> dims;
  if (!parseIntegers(keys["dimsize"], dims, 4) || static_cast<long long>(dims.size()) != ndims)
    return headerRefused("DimSize '" + keys["dimsize"] + "' is not " + std::to_string(ndims) +
                         " integers");
  for (long long d : dims)
    if (d <= 0 || d > (1LL << 31)) return headerRefused("DimSize " + std::to_string(d) + " is not a positive size");
  const long long elem = elementBytes(keys["elementtype"]);
  if (elem == 0) return headerRefused("ElementType '" + keys["elementtype"] + "' is not a MetaImage element type");
  long long channels = 1;
  if (keys.count("elementnumberofchannels") &&
      (!parseInteger(keys["elementnumberofchannels"], channels) || channels < 1 || channels > 64))
    return headerRefused("ElementNumberOfChannels = " + keys["elementnumberofchannels"] + " (1 to 64)");
  while (dims.size() < 3) dims.push_back(1);
  const VolumeSize size = volumeSize({dims[0], dims[1], dims[2], ndims > 3 ? dims[3] : 1}, channels, elem);
  if (!size.ok) return headerRefused("DimSize " + keys["dimsize"] + ": " + size.error);

  const bool compressed = lower(keys["compresseddata"]) == "true";
  // metaio allocates CompressedDataSize bytes for the compressed stream before reading it.
  long long compressedSize = 0;
  if (keys.count("compresseddatasize") &&
      (!parseInteger(keys["compresseddatasize"], compressedSize) || compressedSize < 0))
    return headerRefused("CompressedDataSize = " + keys["compresseddatasize"] + " is not a byte count");
  const bool binary = !keys.count("binarydata") || lower(keys["binarydata"]) == "true";
  long long headerSize = 0;
  if (keys.count("headersize") && (!parseInteger(keys["headersize"], headerSize) || headerSize < -1))
    return headerRefused("HeaderSize = " + keys["headersize"] + " is not a byte count");
  const std::string dataFile = keys["elementdatafile"];
  if (dataFile.empty()) return headerRefused("ElementDataFile is empty");
  const std::string dataLower = lower(dataFile);
  if (dataLower == "list" || dataLower.rfind("list ", 0) == 0)
    return headerRefused("slice lists (ElementDataFile = LIST) are not supported");

  std::vector<std::string> names;
  if (dataLower == "local") {
    std::uint64_t fileSize = 0;
    regularFile(path, fileSize);
    const std::uint64_t available = fileSize - lines.endOffset;
    if (!compressed && binary && available < size.bytes)
      return headerRefused("truncated data: " + bytesText(available) + " after the header, " +
                           bytesText(size.bytes) + " promised");
    if (available == 0) return headerRefused("no data after the header");
    if (compressed && static_cast<std::uint64_t>(compressedSize) > available)
      return headerRefused("CompressedDataSize " + std::to_string(compressedSize) + " is more than the " +
                           bytesText(available) + " after the header");
    return headerOk(size.bytes);
  }
  if (dataFile.find(' ') != std::string::npos) {
    if (!slicePattern(dataFile, names, error)) return headerRefused(error);
  } else {
    names.push_back(dataFile);
  }
  std::uint64_t total = 0;
  for (const std::string& name : names) {
    std::string resolved;
    std::uint64_t fileSize = 0;
    error = dataFileBeside(path, name, resolved, fileSize);
    if (!error.empty()) return headerRefused(error);
    const std::uint64_t skip = headerSize > 0 ? static_cast<std::uint64_t>(headerSize) : 0;
    total += fileSize > skip ? fileSize - skip : 0;
  }
  if (!compressed && binary && total < size.bytes)
    return headerRefused("truncated data: " + names.front() + (names.size() > 1 ? " and the other slices hold " : " holds ") +
                         bytesText(total) + " of the " + bytesText(size.bytes) + " its header promises");
  if (total == 0) return headerRefused("its data file " + names.front() + " is empty");
  if (compressed && static_cast<std::uint64_t>(compressedSize) > total)
    return headerRefused("CompressedDataSize " + std::to_string(compressedSize) + " is more than the " +
                         bytesText(total) + " in " + names.front());
  return headerOk(size.bytes);
}

} // namespace voxlab
