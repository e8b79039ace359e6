// libFuzzer harness: the bounded DICOM folder scan (findDicomSeries: our walk, bounded in depth
// and file count and skipping FIFOs and links to them, then vtk-dicom's vtkDICOMDirectory on the
// regular files) over a small folder tree made from the input (FuzzTree.h: files with fuzzed
// contents, nested folders, links, FIFOs). A success must list non-empty series.
#include "DicomSeries.h"
#include "FuzzFile.h"
#include "FuzzTree.h"

#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const std::string root = voxlab::fuzz::tempDir() + "/tree";
  std::error_code ec;
  fs::remove_all(root, ec);
  fs::create_directory(root, ec);
  voxlab::fuzz::buildTree(root, data, size);
  std::vector<voxlab::DicomSeriesInfo> series;
  std::string error;
  const bool ok = voxlab::findDicomSeries(root, series, error);
  if (!ok && error.empty()) __builtin_trap(); // every refusal says why
  if (ok && series.empty()) __builtin_trap();
  for (const auto& s : series) {
    if (s.files.empty() || s.fileCount != static_cast<int>(s.files.size())) __builtin_trap();
    for (const auto& f : s.files)
      if (f.compare(0, root.size(), root) != 0) __builtin_trap(); // nothing outside the tree
  }
  return 0;
}
