#include "DicomSeries.h"

#include <vtkDICOMDirectory.h>
#include <vtkDICOMItem.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <filesystem>

namespace voxlab {

std::string DicomSeriesInfo::label() const {
  std::string s = modality.empty() ? "?" : modality;
  s += "  " + (description.empty() ? std::string("(no description)") : description);
  s += "  (" + std::to_string(fileCount) + " files)";
  return s;
}

bool findDicomSeries(const std::string& folder, std::vector<DicomSeriesInfo>& series,
                     std::string& error) {
  series.clear();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    error = "'" + folder + "' is not a folder";
    return false;
  }
  constexpr int kScanDepth = 4; // patient/study/series folder trees are rarely deeper
  vtkNew<vtkDICOMDirectory> dir;
  dir->SetDirectoryName(folder.c_str());
  dir->SetScanDepth(kScanDepth);
  dir->RequirePixelDataOn();
  dir->Update();
  for (int i = 0; i < dir->GetNumberOfSeries(); ++i) {
    const vtkDICOMItem& rec = dir->GetSeriesRecord(i);
    DicomSeriesInfo s;
    s.index = i;
    s.uid = rec.Get(DC::SeriesInstanceUID).AsString();
    s.description = rec.Get(DC::SeriesDescription).AsString();
    s.modality = rec.Get(DC::Modality).AsString();
    vtkStringArray* files = dir->GetFileNamesForSeries(i);
    for (vtkIdType f = 0; f < files->GetNumberOfValues(); ++f) {
      s.files.push_back(files->GetValue(f));
    }
    s.fileCount = static_cast<int>(s.files.size());
    series.push_back(std::move(s));
  }
  if (series.empty()) {
    error = "no DICOM image series found in '" + folder + "'";
    return false;
  }
  return true;
}

} // namespace voxlab
