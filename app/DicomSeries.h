#pragma once
// Finding DICOM series in a folder (vtk-dicom's vtkDICOMDirectory) and reading one of them.
#include <string>
#include <vector>

namespace voxlab {

struct DicomSeriesInfo {
  int index = 0;       // position in the directory scan
  std::string uid;     // SeriesInstanceUID
  std::string description;
  std::string modality;
  std::string patient;
  int fileCount = 0;
  std::vector<std::string> files;

  std::string label() const; // "MR  T1 MPRAGE  (120 files)"
};

// Scans `folder` (recursively, a few levels deep). Returns false with a reason in `error` when
// the folder cannot be read or holds no DICOM image series.
bool findDicomSeries(const std::string& folder, std::vector<DicomSeriesInfo>& series,
                     std::string& error);

} // namespace voxlab
