#include "io/DicomProbe.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sys/stat.h>
#include <vector>

namespace voxlab {
namespace {

constexpr std::uint32_t kUndefined = 0xffffffffu;
constexpr std::size_t kMaxElements = 200000; // bounds the walk's time on a crafted header

bool longForm(const unsigned char* vr) {
  static const char* const kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                      "SV", "UC", "UN", "UR", "UT", "UV"};
  if (vr[0] < 'A' || vr[0] > 'Z' || vr[1] < 'A' || vr[1] > 'Z') return true; // unknown: as UN
  for (const char* v : kLong)
    if (vr[0] == v[0] && vr[1] == v[1]) return true;
  return false;
}

std::string tagText(std::uint16_t g, std::uint16_t e) {
  char s[16];
  std::snprintf(s, sizeof s, "(%04X,%04X)", g, e);
  return s;
}

struct Walk {
  const std::vector<unsigned char>& b;
  std::uint64_t fileSize;
  std::size_t pos;
  bool big = false;
  std::uint16_t u16(std::size_t at) const {
    return big ? static_cast<std::uint16_t>(b[at] << 8 | b[at + 1])
               : static_cast<std::uint16_t>(b[at] | b[at + 1] << 8);
  }
  std::uint32_t u32(std::size_t at) const {
    const std::uint32_t lo = u16(at), hi = u16(at + 2);
    return big ? (lo << 16 | hi) : (hi << 16 | lo);
  }
};

} // namespace

std::string dicomHeaderProblem(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return {}; // the scan decides
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> b(static_cast<std::size_t>(
      std::min<std::uint64_t>(static_cast<std::uint64_t>(st.st_size), kDicomProbeBytes)));
  in.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(b.size()));
  b.resize(static_cast<std::size_t>(in.gcount()));
  Walk w{b, static_cast<std::uint64_t>(st.st_size), 0};
  bool part10 = b.size() >= 132 && std::memcmp(b.data() + 128, "DICM", 4) == 0;
  w.pos = part10 ? 132 : 0;
  // Without the Part 10 preamble there is no meta group: explicit VR when the first element's VR
  // looks like one, implicit otherwise.
  bool explicitVr = part10 || (b.size() >= 6 && b[4] >= 'A' && b[4] <= 'Z' && b[5] >= 'A' && b[5] <= 'Z');
  bool inMeta = part10;
  std::string syntax;
  for (std::size_t n = 0; n < kMaxElements; ++n) {
    if (w.pos + 8 > b.size()) return {}; // the end of what was read: nothing claimed too much
    const std::uint16_t g = w.u16(w.pos); // the meta group is little endian, w.big is still false
    if (inMeta && g != 0x0002) {
      // The meta group ended: the data set follows in the transfer syntax's encoding.
      inMeta = false;
      while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' ')) syntax.pop_back();
      if (syntax == "1.2.840.10008.1.2.1.99") return {}; // deflated: vtk-dicom inflates it
      explicitVr = syntax != "1.2.840.10008.1.2";
      w.big = syntax == "1.2.840.10008.1.2.2";
      continue;
    }
    const std::uint16_t e = w.u16(w.pos + 2);
    if (g == 0x7fe0 && e == 0x0010) return {}; // pixel data: the header is over
    std::uint32_t length = 0;
    std::size_t header = 8;
    bool sequence = false, badVr = false;
    if (g == 0xfffe) { // item and delimiters: a length, no VR; an item's elements follow inside
      length = w.u32(w.pos + 4);
      sequence = true;
    } else if (explicitVr) {
      const unsigned char* vr = b.data() + w.pos + 4;
      badVr = vr[0] < 'A' || vr[0] > 'Z' || vr[1] < 'A' || vr[1] > 'Z';
      sequence = vr[0] == 'S' && vr[1] == 'Q';
      if (longForm(vr)) {
        if (w.pos + 12 > b.size()) return {};
        length = w.u32(w.pos + 8);
        header = 12;
      } else {
        length = w.u16(w.pos + 6);
      }
    } else {
      length = w.u32(w.pos + 4);
    }
    const std::uint64_t after = w.fileSize - std::min<std::uint64_t>(w.fileSize, w.pos + header);
    // Every VR is two capital letters. vtk-dicom reads an element without one its own way, which
    // need not be this walk's (fuzz_dicom_scan: (0008,0030) with VR bytes FF FF and a 4-byte
    // length of 255 here, for which vtk-dicom asked malloc for 4 GB), so the file is refused.
    const std::string noVr = "element " + tagText(g, e) + " has no valid VR, so its length is a guess";
    if (length == kUndefined || sequence) { // entered: its items and elements are walked next
      if (length != kUndefined && length > after)
        return "element " + tagText(g, e) + " claims " + std::to_string(length) + " bytes, " +
               std::to_string(after) + " follow it";
      if (badVr) return noVr;
      w.pos += header;
      continue;
    }
    if (length > after)
      return "element " + tagText(g, e) + " claims " + std::to_string(length) + " bytes, " +
             std::to_string(after) + " follow it";
    if (badVr) return noVr;
    if (inMeta && e == 0x0010 && w.pos + header + length <= b.size())
      syntax.assign(reinterpret_cast<const char*>(b.data() + w.pos + header), length);
    w.pos += header + length;
  }
  return {};
}

} // namespace voxlab
