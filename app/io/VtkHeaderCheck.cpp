// VTK's own formats: XML image data (.vti: nesting depth, WholeExtent, piece extent, the first
// point array's type) and legacy structured points (.vtk: DIMENSIONS, POINT_DATA, SCALARS and
// the size of the data after the header).
#include "io/CheckedSize.h"
#include "io/HeaderCheck.h"
#include "io/HeaderFile.h"

#include <cctype>
#include <fstream>
#include <map>

namespace voxlab {
namespace {
using namespace header;

constexpr int kMaxXmlDepth = 32; // a .vti is 5 levels deep

// Depth of the XML markup up to <AppendedData> (whose bytes are binary), scanned as a stream so
// a file nested 400 000 deep costs no memory and no stack.
std::string xmlDepthProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  enum { Text, TagStart, InTag, Special } state = Text;
  int depth = 0;
  bool opening = false, nameDone = true;
  char quote = 0, prev = 0;
  std::string name;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      const char c = buf[static_cast<std::size_t>(i)];
      switch (state) {
      case Text:
        if (c == '<') state = TagStart;
        break;
      case TagStart:
        if (c == '?' || c == '!') {
          state = Special;
        } else if (c == '/') {
          opening = false;
          --depth;
          state = InTag;
        } else {
          opening = true;
          nameDone = false;
          name.assign(1, c);
          if (++depth > kMaxXmlDepth)
            return "its XML is nested deeper than " + std::to_string(kMaxXmlDepth) + " levels";
          state = InTag;
        }
        break;
      case InTag:
        if (opening && !nameDone) {
          if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '>' || c == '/')
            nameDone = true;
          else if (name.size() < 16)
            name += c;
        }
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          if (opening && prev == '/') --depth;
          if (opening && name.rfind("AppendedData", 0) == 0) return {}; // binary from here on
          state = Text;
        }
        break;
      case Special:
        if (c == '>') state = Text;
        break;
      }
      prev = c;
    }
  }
  return {};
}

// The value of attribute `key` in the tag that starts at `from` (attributes may be separated by
// any white space, newlines included).
bool attribute(const std::string& text, std::size_t from, const std::string& key, std::string& value) {
  const std::size_t end = text.find('>', from);
  std::size_t at = from;
  for (;;) {
    at = text.find(key + "=\"", at + 1);
    if (at == std::string::npos || at > end) return false;
    const char before = text[at - 1];
    if (before == ' ' || before == '\t' || before == '\n' || before == '\r') break;
  }
  const std::size_t b = at + key.size() + 2;
  const std::size_t e = text.find('"', b);
  if (e == std::string::npos) return false;
  value = text.substr(b, e - b);
  return true;
}

bool extentSize(const std::string& text, VolumeSize& size, std::string& error,
                long long components = 1, long long elem = 1) {
  std::vector<long long> e;
  if (!parseIntegers(text, e, 6) || e.size() != 6) {
    error = "'" + text + "' is not six integers";
    return false;
  }
  for (long long v : e) {
    if (v < -(1LL << 31) || v > (1LL << 31)) { // VTK's extents are ints; also keeps e1 - e0 defined
      error = "'" + text + "' holds " + std::to_string(v) + ", beyond an extent's range";
      return false;
    }
  }
  size = volumeSize({e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1}, components, elem);
  error = size.error;
  return size.ok;
}
} // namespace

HeaderCheck checkVtiHeader(const std::string& path) {
  std::string text, error;
  bool whole = false;
  if (!readHead(path, kMaxHeaderBytes, text, whole, error)) return headerRefused(error);
  if (text.find("<VTKFile") == std::string::npos) return headerRefused("not a VTK XML file (no <VTKFile>)");
  const std::string depth = xmlDepthProblem(path);
  if (!depth.empty()) return headerRefused(depth);
  const std::size_t image = text.find("<ImageData");
  std::string whole6;
  if (image == std::string::npos || !attribute(text, image, "WholeExtent", whole6))
    return headerRefused("no <ImageData WholeExtent=...> in its first " + std::to_string(kMaxHeaderBytes) + " bytes");
  long long components = 1, elem = 1;
  const std::size_t points = text.find("<PointData", image);
  const std::size_t array = points == std::string::npos ? points : text.find("<DataArray", points);
  if (array != std::string::npos) {
    static const std::map<std::string, long long> sizes = {
        {"Int8", 1}, {"UInt8", 1}, {"Int16", 2}, {"UInt16", 2}, {"Int32", 4}, {"UInt32", 4},
        {"Int64", 8}, {"UInt64", 8}, {"Float32", 4}, {"Float64", 8}};
    std::string type, comps;
    if (attribute(text, array, "type", type)) {
      const auto it = sizes.find(type);
      if (it == sizes.end()) return headerRefused("DataArray type '" + type + "' is not a number type");
      elem = it->second;
    }
    if (attribute(text, array, "NumberOfComponents", comps) &&
        (!parseInteger(comps, components) || components < 1 || components > 64))
      return headerRefused("NumberOfComponents=\"" + comps + "\" (1 to 64)");
  }
  VolumeSize size;
  if (!extentSize(whole6, size, error, components, elem)) return headerRefused("WholeExtent " + error);
  const std::size_t piece = text.find("<Piece", image);
  std::string pieceExtent;
  if (piece != std::string::npos && attribute(text, piece, "Extent", pieceExtent)) {
    VolumeSize p;
    if (!extentSize(pieceExtent, p, error)) return headerRefused("Piece Extent " + error);
    if (p.voxels > size.voxels) return headerRefused("a piece's extent is larger than the WholeExtent");
  }
  return headerOk(size.bytes);
}

namespace {
// The header ends where data begins: after SCALARS' LOOKUP_TABLE line, or at an attribute
// whose data follows its own line at once (then the data size is not judged here).
std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool endsLegacyHeader(const std::string& line) {
  const std::string l = lower(trim(line));
  for (const char* k : {"lookup_table", "color_scalars", "vectors", "normals", "tensors", "field",
                        "texture_coordinates"}) {
    if (l.rfind(k, 0) == 0) return true;
  }
  return false;
}

long long legacyTypeBytes(const std::string& t) {
  static const std::map<std::string, long long> sizes = {
      {"unsigned_char", 1}, {"char", 1}, {"unsigned_short", 2}, {"short", 2},
      {"unsigned_int", 4}, {"int", 4}, {"unsigned_long", 8}, {"long", 8}, {"float", 4},
      {"double", 8}, {"vtkidtype", 8}, {"vtktypeint64", 8}, {"vtktypeuint64", 8}};
  const auto it = sizes.find(lower(t));
  return it == sizes.end() ? 0 : it->second;
}
} // namespace

HeaderCheck checkLegacyVtkHeader(const std::string& path) {
  std::string text, error;
  bool whole = false;
  if (!readHead(path, kMaxHeaderBytes, text, whole, error)) return headerRefused(error);
  if (text.rfind("# vtk DataFile", 0) != 0) return headerRefused("not a legacy VTK file (no '# vtk DataFile' line)");
  Lines lines;
  if (!splitLines(text, false, endsLegacyHeader, lines, error)) return headerRefused(error);
  if (lines.lines.size() < 4) return headerRefused("the header is cut short");
  const std::string format = trim(lines.lines[2]);
  const bool binary = lower(format) == "binary";
  if (!binary && lower(format) != "ascii") return headerRefused("third line is '" + format + "', not ASCII or BINARY");
  if (lower(trim(lines.lines[3])) != "dataset structured_points")
    return headerRefused("'" + trim(lines.lines[3]) + "' is not an image (VoxLab reads DATASET STRUCTURED_POINTS)");
  std::vector<long long> dims;
  long long pointData = -1, components = 1, elem = 0;
  bool cellDataFirst = false;
  for (std::size_t i = 4; i < lines.lines.size(); ++i) {
    const std::string line = trim(lines.lines[i]);
    const std::string word = upper(line.substr(0, line.find(' ')));
    const std::string rest = line.size() > word.size() ? line.substr(word.size() + 1) : std::string();
    if (word == "DIMENSIONS") {
      if (!parseIntegers(rest, dims, 3) || dims.size() != 3)
        return headerRefused("DIMENSIONS '" + rest + "' is not three integers");
    } else if (word == "POINT_DATA") {
      if (!parseInteger(rest, pointData)) return headerRefused("POINT_DATA '" + rest + "' is not a count");
    } else if (word == "CELL_DATA" && pointData < 0) {
      cellDataFirst = true;
    } else if (word == "SCALARS" && pointData >= 0) {
      std::vector<std::string> parts;
      for (std::size_t p = 0, q; p < rest.size(); p = q + 1) {
        q = std::min(rest.find(' ', p), rest.size());
        if (q > p) parts.push_back(rest.substr(p, q - p));
      }
      if (parts.size() < 2) return headerRefused("SCALARS '" + rest + "' names no type");
      elem = legacyTypeBytes(parts[1]);
      if (elem == 0) return headerRefused("SCALARS type '" + parts[1] + "' is not supported");
      if (parts.size() > 2 && (!parseInteger(parts[2], components) || components < 1 || components > 4))
        return headerRefused("SCALARS components '" + parts[2] + "' (1 to 4)");
    }
  }
  if (dims.empty()) return headerRefused("the header has no DIMENSIONS");
  const VolumeSize size = volumeSize({dims[0], dims[1], dims[2]}, components, elem > 0 ? elem : 1);
  if (!size.ok) return headerRefused("DIMENSIONS " + std::to_string(dims[0]) + " " +
                                     std::to_string(dims[1]) + " " + std::to_string(dims[2]) + ": " + size.error);
  if (pointData >= 0 && static_cast<std::uint64_t>(pointData) != size.voxels)
    return headerRefused("POINT_DATA " + std::to_string(pointData) + " does not match DIMENSIONS (" +
                         std::to_string(size.voxels) + " points)");
  const bool lookupTable = lines.stopped && lower(trim(lines.lines.back())).rfind("lookup_table", 0) == 0;
  if (cellDataFirst || !lookupTable || elem == 0) {
    if (pointData < 0) return headerRefused("the header holds no POINT_DATA");
    return headerOk(size.bytes); // COLOR_SCALARS, FIELD, ...: VTK's reader judges the data
  }
  std::uint64_t fileSize = 0;
  regularFile(path, fileSize);
  const std::uint64_t available = fileSize - lines.endOffset;
  if (binary && available < size.bytes)
    return headerRefused("truncated data: " + bytesText(available) + " after the header, " +
                         bytesText(size.bytes) + " promised");
  if (!binary && available < 2 * size.voxels * static_cast<std::uint64_t>(components) - 1)
    return headerRefused("truncated data: " + bytesText(available) + " of text cannot hold " +
                         std::to_string(size.voxels * static_cast<std::uint64_t>(components)) + " values");
  return headerOk(size.bytes);
}

} // namespace voxlab
