// NRRD (.nrrd with attached data after a blank line, .nhdr with a detached data file): the magic
// line, dimension, sizes, type and encoding are checked, then where the data is and its size.
// vtkNrrdReader hangs on a header cut mid-line or holding a NUL byte and crashes without
// `sizes`, so none of that reaches it.
#include "io/CheckedSize.h"
#include "io/HeaderCheck.h"
#include "io/HeaderFile.h"

#include <map>

namespace voxlab {
namespace {
using namespace header;

long long typeBytes(const std::string& t) {
  static const std::map<std::string, long long> sizes = {
      {"signed char", 1}, {"int8", 1}, {"int8_t", 1}, {"uchar", 1}, {"unsigned char", 1},
      {"uint8", 1}, {"uint8_t", 1}, {"short", 2}, {"short int", 2}, {"signed short", 2},
      {"signed short int", 2}, {"int16", 2}, {"int16_t", 2}, {"ushort", 2},
      {"unsigned short", 2}, {"unsigned short int", 2}, {"uint16", 2}, {"uint16_t", 2},
      {"int", 4}, {"signed int", 4}, {"int32", 4}, {"int32_t", 4}, {"uint", 4},
      {"unsigned int", 4}, {"uint32", 4}, {"uint32_t", 4}, {"longlong", 8}, {"long long", 8},
      {"long long int", 8}, {"signed long long", 8}, {"signed long long int", 8}, {"int64", 8},
      {"int64_t", 8}, {"ulonglong", 8}, {"unsigned long long", 8},
      {"unsigned long long int", 8}, {"uint64", 8}, {"uint64_t", 8}, {"float", 4},
      {"double", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}
} // namespace

HeaderCheck checkNrrdHeader(const std::string& path) {
  std::string text, error;
  bool whole = false;
  if (!readHead(path, kMaxHeaderBytes, text, whole, error)) return headerRefused(error);
  if (text.size() < 8 || text.compare(0, 7, "NRRD000") != 0 || text[7] < '1' || text[7] > '5')
    return headerRefused("not a NRRD file (no NRRD0001..NRRD0005 magic line)");
  Lines lines;
  if (!splitLines(text, true, nullptr, lines, error)) return headerRefused(error);
  if (lines.cutMidLine)
    return headerRefused(whole ? "the header ends in the middle of a line"
                               : "no blank line ends the header in its first " +
                                     std::to_string(kMaxHeaderBytes) + " bytes");
  std::map<std::string, std::string> keys;
  for (std::size_t i = 1; i < lines.lines.size(); ++i) {
    const std::string& line = lines.lines[i];
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) {
      if (line.find(":=") != std::string::npos) continue; // key/value pairs: free text
      return headerRefused("header line " + std::to_string(i + 1) + " is not 'field: value'");
    }
    keys[lower(trim(line.substr(0, colon)))] = trim(line.substr(colon + 2));
  }
  auto key = [&](const char* a, const char* b) {
    return keys.count(a) ? keys[a] : keys.count(b) ? keys[b] : std::string();
  };
  long long dimension = 0;
  if (!keys.count("dimension")) return headerRefused("the header has no 'dimension' field");
  if (!parseInteger(keys["dimension"], dimension) || dimension < 1 || dimension > 4)
    return headerRefused("dimension: " + keys["dimension"] + " (VoxLab reads 1 to 4)");
  if (!keys.count("sizes")) return headerRefused("the header has no 'sizes' field");
  std::vector<long long> sizes;
  if (!parseIntegers(keys["sizes"], sizes, 4) || static_cast<long long>(sizes.size()) != dimension)
    return headerRefused("sizes: '" + keys["sizes"] + "' is not " + std::to_string(dimension) +
                         " integers");
  for (long long s : sizes)
    if (s <= 0 || s > (1LL << 31)) return headerRefused("sizes: " + std::to_string(s) + " is not a positive size");
  const long long elem = typeBytes(lower(keys["type"]));
  if (elem == 0) return headerRefused("type: '" + keys["type"] + "' is not a supported NRRD type");
  while (sizes.size() < 4) sizes.push_back(1);
  const VolumeSize size = volumeSize({sizes[0], sizes[1], sizes[2], sizes[3]}, 1, elem);
  if (!size.ok) return headerRefused("sizes: " + keys["sizes"] + ": " + size.error);
  const std::string encoding = lower(keys["encoding"]);
  const bool raw = encoding == "raw";
  const bool ascii = encoding == "ascii" || encoding == "text" || encoding == "txt";
  if (!raw && !ascii && encoding != "gzip" && encoding != "gz")
    return headerRefused("encoding: '" + keys["encoding"] + "' (VoxLab reads raw, ascii and gzip)");
  long long byteSkip = 0, lineSkip = 0;
  const std::string bs = key("byte skip", "byteskip"), ls = key("line skip", "lineskip");
  if (!bs.empty() && (!parseInteger(bs, byteSkip) || byteSkip < -1))
    return headerRefused("byte skip: " + bs + " is not a byte count");
  if (!ls.empty() && (!parseInteger(ls, lineSkip) || lineSkip < 0))
    return headerRefused("line skip: " + ls + " is not a line count");

  std::uint64_t available = 0;
  const std::string dataFile = key("data file", "datafile");
  if (dataFile.empty()) {
    if (!lines.stopped) return headerRefused("the header holds no data and names no data file");
    std::uint64_t fileSize = 0;
    regularFile(path, fileSize);
    available = fileSize - lines.endOffset;
  } else {
    if (dataFile.find(' ') != std::string::npos || lower(dataFile).rfind("list", 0) == 0)
      return headerRefused("data file: '" + dataFile + "' (lists and patterns of data files are not supported)");
    std::string resolved;
    error = dataFileBeside(path, dataFile, resolved, available);
    if (!error.empty()) return headerRefused(error);
  }
  const std::uint64_t skip = byteSkip > 0 ? static_cast<std::uint64_t>(byteSkip) : 0;
  if (raw && lineSkip == 0 && (available < skip || available - skip < size.bytes))
    return headerRefused("truncated data: " + bytesText(available > skip ? available - skip : 0) +
                         " of data, " + bytesText(size.bytes) + " promised by its sizes");
  if (ascii && available < 2 * size.voxels - 1)
    return headerRefused("truncated data: " + bytesText(available) + " of text cannot hold " +
                         std::to_string(size.voxels) + " values");
  if (available == 0) return headerRefused("no data");
  return headerOk(size.bytes);
}

} // namespace voxlab
