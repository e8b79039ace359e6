#pragma once
// Loads a volume from any supported source into a vtkImageData with its VolumeInfo. Pure VTK
// (no Qt) so it can run on a worker thread, in `voxlab info` and in tests. Never throws: every
// failure comes back as a message naming the file and the reason. Every file passes the header
// check (io/HeaderCheck.h) and the memory budget (MemoryBudget.h) before a reader allocates;
// what VTK prints during the read becomes the message (VTK's logger may still echo an error
// to stderr).
#include <functional>
#include <string>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include "VolumeInfo.h"

namespace voxlab {

struct LoadedVolume {
  vtkSmartPointer<vtkImageData> image; // one component, spacing and origin set
  VolumeInfo info;
  std::string source; // the path or generated spec it came from
  std::string displayName;
};

struct LoadOptions {
  // For a DICOM folder holding several series: which one (DicomSeriesInfo::index); -1 means
  // the first, and the note in VolumeInfo says how many there were.
  int dicomSeries = -1;
  // Modality to assume when the file does not state one (e.g. "MR" for the MRI templates).
  std::string modalityHint;
  // Called with 0..1 as reading proceeds; return false to cancel.
  std::function<bool(double fraction)> progress;
};

struct LoadResult {
  bool ok = false;
  bool cancelled = false;
  std::string error; // "cannot read 'x.fld': truncated data (...)"
  LoadedVolume volume;
};

// `source` is a file path, a DICOM folder, or "generated:<field>[:<n>]" with a field id from
// core::analyticFields() and n voxels per axis (default 64).
LoadResult loadVolume(const std::string& source, const LoadOptions& options = {});

} // namespace voxlab
