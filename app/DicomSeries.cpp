#include "DicomSeries.h"

#include "io/DicomProbe.h"

#include <vtkDICOMDirectory.h>
#include <vtkDICOMItem.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <exception>
#include <filesystem>
#include <new>

namespace voxlab {

std::string DicomSeriesInfo::label() const {
  std::string s = modality.empty() ? "?" : modality;
  s += "  " + (description.empty() ? std::string("(no description)") : description);
  s += "  (" + std::to_string(fileCount) + " files)";
  return s;
}

namespace {
bool scan(const std::string& folder, std::vector<DicomSeriesInfo>& series, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    error = "'" + folder + "' is not a folder";
    return false;
  }
  // The folder is walked here, bounded in depth and file count, and only regular files reach
  // vtkDICOMDirectory: a FIFO or device among them would block the scan, and `voxlab info /`
  // must not walk the whole disk.
  constexpr int kScanDepth = 4; // patient/study/series folder trees are rarely deeper
  constexpr std::size_t kMaxFiles = 20000;
  vtkNew<vtkStringArray> names;
  std::size_t skipped = 0, refused = 0;
  std::string firstClaim; // the first refused file and why, for the message
  bool tooMany = false;
  namespace fs = std::filesystem;
  for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it.depth() >= kScanDepth) it.disable_recursion_pending();
    std::error_code statError;
    if (it->is_directory(statError)) continue;
    if (!it->is_regular_file(statError)) { // follows links: a link to a FIFO is skipped too
      ++skipped;
      continue;
    }
    // vtk-dicom allocates what a header claims; a file claiming more than it holds never gets there.
    const std::string claim = dicomHeaderProblem(it->path().string());
    if (!claim.empty()) {
      if (firstClaim.empty()) firstClaim = it->path().filename().string() + ": " + claim;
      ++refused;
      continue;
    }
    if (static_cast<std::size_t>(names->GetNumberOfValues()) >= kMaxFiles) {
      tooMany = true;
      break;
    }
    names->InsertNextValue(it->path().string());
  }
  if (tooMany) {
    error = "'" + folder + "' holds more than " + std::to_string(kMaxFiles) +
            " files within " + std::to_string(kScanDepth) + " folder levels; open the series' own folder";
    return false;
  }
  vtkNew<vtkDICOMDirectory> dir;
  dir->SetInputFileNames(names);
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
    error = "no DICOM image series found in '" + folder + "'" +
            (skipped ? " (" + std::to_string(skipped) + " entries that are not regular files skipped)" : "") +
            (refused ? " (" + std::to_string(refused) + " files whose header claims more than they hold, e.g. " +
                           firstClaim + ")"
                     : "");
    return false;
  }
  return true;
}
} // namespace

bool findDicomSeries(const std::string& folder, std::vector<DicomSeriesInfo>& series,
                     std::string& error) {
  series.clear();
  // The window calls this outside the loader's boundary, and vtk-dicom sizes a header element by
  // what the file claims (fuzzing found a 1.2 KB file for which it asks for 822 MB): whatever it
  // throws becomes the reason, never an exception in the caller.
  try {
    return scan(folder, series, error);
  } catch (const std::bad_alloc&) {
    error = "out of memory while reading the DICOM headers in '" + folder + "'";
  } catch (const std::exception& e) {
    error = "reading the DICOM headers in '" + folder + "' failed: " + e.what();
  }
  series.clear();
  return false;
}

} // namespace voxlab
