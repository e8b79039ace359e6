#include "SampleVolumes.h"

#include "core/AnalyticField.h"

#include <filesystem>

namespace voxlab {
namespace {
constexpr const char* kMricronTemplates = "/usr/share/mricron/templates/";
constexpr int kGeneratedDefaultSize = 128;
} // namespace

std::string defaultCtPath() {
  return "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
}

std::vector<SampleVolume> sampleVolumes() {
  std::vector<SampleVolume> list;
  std::error_code ec;
  auto file = [&](std::string id, std::string label, std::string path, std::string modality,
                  std::string package) {
    SampleVolume s{std::move(id), std::move(label), path, std::move(modality), std::move(package),
                   std::filesystem::is_regular_file(path, ec), false};
    list.push_back(std::move(s));
  };
  file("cranium-ct", "Head CT (InVesalius Cranium)", defaultCtPath(), "CT", "invesalius-examples");
  const std::string t = kMricronTemplates;
  file("ch2", "MRI T1 template Colin27 (ch2)", t + "ch2.nii.gz", "MR", "mricron-data");
  file("ch2better", "MRI T1 Colin27, better resolution", t + "ch2better.nii.gz", "MR",
       "mricron-data");
  file("ch2bet", "MRI T1 Colin27, brain extracted", t + "ch2bet.nii.gz", "MR", "mricron-data");
  file("inia19", "MRI INIA19 rhesus brain", t + "inia19-t1-brain.nii.gz", "MR", "mricron-data");
  for (const auto& f : core::analyticFields()) {
    for (int n : {64, kGeneratedDefaultSize, 256}) {
      SampleVolume s;
      s.id = "generated-" + std::string(f.id) + "-" + std::to_string(n);
      s.label = std::string(f.label) + " " + std::to_string(n) + "\u00b3";
      s.source = "generated:" + std::string(f.id) + ":" + std::to_string(n);
      s.available = true;
      s.generated = true;
      list.push_back(std::move(s));
    }
  }
  return list;
}

const SampleVolume* findSample(const std::vector<SampleVolume>& samples, const std::string& id) {
  for (const auto& s : samples) {
    if (s.id == id) {
      return &s;
    }
  }
  return nullptr;
}

SampleVolume defaultSample(std::string& fallbackReason) {
  const auto samples = sampleVolumes();
  const SampleVolume* ct = findSample(samples, "cranium-ct");
  if (ct && ct->available) {
    fallbackReason.clear();
    return *ct;
  }
  fallbackReason = "the default head CT " + defaultCtPath() +
                   " is missing (install the Debian package invesalius-examples); "
                   "showing a generated Marschner-Lobb volume instead";
  const SampleVolume* ml =
      findSample(samples, "generated-marschner-lobb-" + std::to_string(kGeneratedDefaultSize));
  return *ml;
}

} // namespace voxlab
