#include "io/MetaImageCheck.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace voxlab {
namespace {
namespace fs = std::filesystem;

long long elementBytes(const std::string& type) {
  static const std::map<std::string, long long> sizes = {
      {"MET_CHAR", 1},   {"MET_UCHAR", 1}, {"MET_SHORT", 2},  {"MET_USHORT", 2},
      {"MET_INT", 4},    {"MET_UINT", 4},  {"MET_LONG", 4},   {"MET_ULONG", 4},
      {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}, {"MET_FLOAT", 4}, {"MET_DOUBLE", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}
} // namespace

std::string checkMetaImageData(const std::string& headerPath) {
  std::ifstream in(headerPath, std::ios::binary);
  std::map<std::string, std::string> keys;
  std::string line;
  long long headerBytes = 0;
  while (std::getline(in, line)) {
    headerBytes += static_cast<long long>(line.size()) + 1;
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      continue;
    }
    const std::string key = trim(line.substr(0, eq));
    keys[key] = trim(line.substr(eq + 1));
    if (key == "ElementDataFile") {
      break; // by the format's rule the last header line
    }
  }
  if (keys.count("CompressedData") && keys["CompressedData"] == "True") {
    return {};
  }
  const std::string dataFile = keys["ElementDataFile"];
  if (dataFile.empty() || dataFile.find(' ') != std::string::npos || dataFile == "LIST") {
    return {}; // missing (the reader will say so) or a slice list
  }
  long long expected = elementBytes(keys["ElementType"]);
  std::istringstream dims(keys["DimSize"]);
  long long d = 0;
  int count = 0;
  while (dims >> d) {
    expected *= d;
    ++count;
  }
  if (expected <= 0 || count == 0) {
    return {};
  }
  if (keys.count("ElementNumberOfChannels")) {
    expected *= std::max(1LL, std::atoll(keys["ElementNumberOfChannels"].c_str()));
  }
  std::error_code ec;
  const bool local = dataFile == "LOCAL";
  const fs::path data = local ? fs::path(headerPath) : fs::path(headerPath).parent_path() / dataFile;
  const auto size = fs::file_size(data, ec);
  if (ec) {
    return "its data file '" + data.string() + "' cannot be read";
  }
  long long available = static_cast<long long>(size);
  const long long skip = keys.count("HeaderSize") ? std::atoll(keys["HeaderSize"].c_str()) : 0;
  available -= local ? headerBytes : (skip > 0 ? skip : 0);
  if (available < expected) {
    return "truncated data: " + data.filename().string() + " holds " + std::to_string(available) +
           " of the " + std::to_string(expected) + " bytes its header promises";
  }
  return {};
}

} // namespace voxlab
