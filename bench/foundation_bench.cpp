// Load time of every volume under a data folder (default ../shared/data) and the frame time of
// each VTK mapper on the default head CT. Prints Markdown tables; run under a display or Xvfb:
//   xvfb-run -a build/release/bin/voxlab_bench_foundation [DATA_DIR] [--size WxH] [--frames N]
#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeFormat.h"
#include "VolumeLoader.h"
#include "vtk/MapperCatalog.h"

#include <vtkNew.h>
#include <vtkTimerLog.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace voxlab;

namespace {
constexpr int kLoadRepeats = 3;

std::vector<std::string> volumesUnder(const fs::path& root) {
  std::vector<std::string> found;
  std::set<std::string> dicomFolders;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); it != fs::recursive_directory_iterator(); ++it) {
    const std::string p = it->path().string();
    const VolumeFormat f = detectFormat(p);
    if (it->is_regular_file() && f == VolumeFormat::Dicom) {
      dicomFolders.insert(it->path().parent_path().string());
    } else if (it->is_regular_file() && f != VolumeFormat::Unknown) {
      found.push_back(p);
    }
  }
  found.insert(found.end(), dicomFolders.begin(), dicomFolders.end());
  std::sort(found.begin(), found.end());
  return found;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
} // namespace

int main(int argc, char** argv) {
  std::string dataDir = "../shared/data";
  int width = 800, height = 600, frames = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size" && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &width, &height);
    else if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    else dataDir = a;
  }
  std::printf("## Load times (median of %d loads each, includes range + histogram)\n\n", kLoadRepeats);
  std::printf("| volume | format | dimensions | type | load ms |\n|---|---|---|---|---|\n");
  std::vector<std::string> sources = fs::is_directory(dataDir) ? volumesUnder(dataDir) : std::vector<std::string>{};
  sources.insert(sources.begin(), defaultCtPath());
  for (const std::string& s : sources) {
    std::vector<double> ms;
    LoadResult r;
    for (int k = 0; k < kLoadRepeats; ++k) {
      const double t0 = vtkTimerLog::GetUniversalTime();
      r = loadVolume(s);
      ms.push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - t0));
      if (!r.ok) break;
    }
    if (!r.ok) {
      std::printf("| %s | FAILED: %s | | | |\n", s.c_str(), r.error.c_str());
      continue;
    }
    const VolumeInfo& i = r.volume.info;
    std::printf("| %s | %s | %dx%dx%d | %s | %.1f |\n", s.c_str(), i.format.c_str(), i.dims[0], i.dims[1],
                i.dims[2], i.scalarType.c_str(), median(ms));
  }
  std::fflush(stdout);

  LoadResult ct = loadVolume(defaultCtPath());
  if (!ct.ok) {
    std::printf("\nno default CT (%s): skipping frame times\n", ct.error.c_str());
    return 0;
  }
  vtkNew<vtkVolumeProperty> property;
  const TransferPreset& tf = defaultPresetFor(ct.volume.info.modality, ct.volume.info.range[0]);
  applyPreset(tf, ct.volume.info.range[0], ct.volume.info.range[1], property);
  std::printf("\n## Frame times, default CT, preset %s, %dx%d, single view (median of %d after a first frame)\n\n",
              tf.id.c_str(), width, height, frames);
  std::printf("| mapper | first frame ms | median frame ms |\n|---|---|---|\n");
  for (const auto& m : mapperCatalog()) {
    OffscreenRequest req;
    req.leftMapper = m.id;
    req.width = width;
    req.height = height;
    req.timedFrames = frames;
    OffscreenResult r = renderOffscreen(ct.volume, property, req);
    if (!r.ok) {
      std::printf("| %s | FAILED: %s | |\n", m.id.c_str(), r.error.c_str());
      continue;
    }
    std::printf("| %s | %.1f | %.1f |\n", m.id.c_str(), r.firstFrameMs[0], r.medianFrameMs[0]);
    std::fflush(stdout);
  }
  return 0;
}
