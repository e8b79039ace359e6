#pragma once
// The built-in data VoxLab can open without the user naming a file: the head CT and MRI
// templates that Debian packages install, and analytic volumes generated in memory.
#include <string>
#include <vector>

namespace voxlab {

struct SampleVolume {
  std::string id;       // "cranium-ct", "ch2", "generated-marschner-lobb"
  std::string label;    // menu text
  std::string source;   // path or "generated:..." spec for loadVolume()
  std::string modality; // hint when the file does not say
  std::string package;  // Debian package that provides it, empty when generated
  bool available = false;
  bool generated = false;
};

// Where Debian's invesalius-examples package puts the default head CT.
std::string defaultCtPath();

std::vector<SampleVolume> sampleVolumes();
const SampleVolume* findSample(const std::vector<SampleVolume>& samples, const std::string& id);

// The data VoxLab opens when none is named: the head CT, or a generated volume when that file
// is missing, in which case `fallbackReason` says why.
SampleVolume defaultSample(std::string& fallbackReason);

} // namespace voxlab
