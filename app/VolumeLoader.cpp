#include "VolumeLoader.h"

#include "DicomSeries.h"
#include "MemoryBudget.h"
#include "ReaderRun.h"
#include "VolumeFormat.h"
#include "core/AnalyticField.h"
#include "io/CheckedSize.h"
#include "io/FldReader.h"
#include "io/HeaderCheck.h"
#include "io/Inv3Reader.h"

#include <vtkAlgorithm.h>
#include <vtkDICOMReader.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkStructuredPoints.h>
#include <vtkStructuredPointsReader.h>
#include <vtkXMLImageDataReader.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <new>

namespace voxlab {
namespace {
namespace fs = std::filesystem;

constexpr int kDefaultGeneratedSize = 64;
constexpr int kMaxGeneratedSize = 1024;

LoadResult failure(const std::string& source, const std::string& reason) {
  return loadFailure(source, reason);
}

LoadResult loadGenerated(const std::string& source) {
  // generated:<field>[:<n>]
  const std::string rest = source.substr(std::string("generated:").size());
  const auto colon = rest.find(':');
  const std::string id = rest.substr(0, colon);
  int n = kDefaultGeneratedSize;
  if (colon != std::string::npos) {
    try {
      n = std::stoi(rest.substr(colon + 1));
    } catch (...) {
      n = 0;
    }
  }
  const core::AnalyticFieldInfo* field = core::findAnalyticField(id);
  if (!field) {
    std::string known;
    for (const auto& f : core::analyticFields()) {
      known += (known.empty() ? "" : ", ") + std::string(f.id);
    }
    return failure(source, "unknown generated field '" + id + "' (known: " + known + ")");
  }
  if (n < 2 || n > kMaxGeneratedSize) {
    return failure(source, "size must be 2.." + std::to_string(kMaxGeneratedSize));
  }
  const VolumeSize size = volumeSize({n, n, n}, 1, sizeof(float));
  const std::string budget = size.ok ? checkMemoryBudget(size.bytes) : size.error;
  if (!budget.empty()) {
    return failure(source, budget);
  }
  std::vector<float> values;
  core::sampleField(field->kind, n, n, n, values);
  LoadResult r;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName("scalars");
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  image->GetPointData()->SetScalars(array);
  r.volume.image = image;
  r.volume.displayName = std::string(field->label) + " " + std::to_string(n) + "^3";
  r.ok = true;
  return r;
}

LoadResult loadDicom(const std::string& source, const LoadOptions& options) {
  std::error_code ec;
  const std::string folder =
      fs::is_directory(source, ec) ? source : fs::path(source).parent_path().string();
  std::vector<DicomSeriesInfo> series;
  std::string error;
  if (!findDicomSeries(folder, series, error)) {
    return failure(source, error);
  }
  int pick = options.dicomSeries < 0 ? 0 : options.dicomSeries;
  if (!fs::is_directory(source, ec)) { // one file named: the series that holds it
    const auto target = fs::weakly_canonical(source, ec);
    for (const auto& s : series) {
      for (const auto& f : s.files) {
        if (fs::weakly_canonical(f, ec) == target) {
          pick = s.index;
        }
      }
    }
  }
  if (pick >= static_cast<int>(series.size())) {
    return failure(source, "series " + std::to_string(pick) + " requested, the folder holds " +
                               std::to_string(series.size()));
  }
  const DicomSeriesInfo& chosen = series[static_cast<std::size_t>(pick)];
  vtkNew<vtkDICOMReader> reader;
  vtkNew<vtkStringArray> files;
  for (const auto& f : chosen.files) {
    files->InsertNextValue(f);
  }
  reader->SetFileNames(files);
  reader->SortingOn();     // by position along the slice normal, not by file name
  reader->AutoRescaleOn(); // apply Rescale Slope / Intercept (Hounsfield units for CT)
  LoadResult r = runReader(reader, source, options);
  if (r.ok) {
    r.volume.info.modality = chosen.modality;
    r.volume.displayName = chosen.description.empty() ? fs::path(folder).filename().string()
                                                      : chosen.description;
    if (series.size() > 1) {
      r.volume.info.note = "series " + std::to_string(pick + 1) + " of " +
                           std::to_string(series.size()) + " in the folder";
    }
  }
  return r;
}

vtkSmartPointer<vtkAlgorithm> fileReader(VolumeFormat format, const std::string& path,
                                         std::string& error) {
  switch (format) {
  case VolumeFormat::Fld: {
    auto r = vtkSmartPointer<FldReader>::New();
    r->SetFileName(path.c_str());
    return r;
  }
  case VolumeFormat::MetaImage: {
    auto r = vtkSmartPointer<vtkMetaImageReader>::New();
    r->SetFileName(path.c_str());
    return r;
  }
  case VolumeFormat::Nifti: {
    auto r = vtkSmartPointer<vtkNIFTIImageReader>::New();
    r->SetFileName(path.c_str());
    return r;
  }
  case VolumeFormat::Nrrd: {
    auto r = vtkSmartPointer<vtkNrrdReader>::New();
    r->SetFileName(path.c_str());
    return r;
  }
  case VolumeFormat::VtkXmlImage: {
    auto r = vtkSmartPointer<vtkXMLImageDataReader>::New();
    r->SetFileName(path.c_str());
    return r;
  }
  case VolumeFormat::VtkLegacy: {
    auto r = vtkSmartPointer<vtkStructuredPointsReader>::New();
    r->SetFileName(path.c_str());
    return r;
  }
  case VolumeFormat::Inv3: {
    auto r = vtkSmartPointer<Inv3Reader>::New();
    r->SetFileName(path.c_str());
    return r;
  }
  default:
    error = "unsupported format";
    return nullptr;
  }
}

std::string unsupportedReason(const std::string& path) {
  std::string exts;
  for (const auto& f : volumeFormats()) {
    for (const char* e : f.extensions) {
      exts += (exts.empty() ? "" : " ") + std::string(e);
    }
  }
  return "unsupported file type '" + fs::path(path).extension().string() +
         "' (VoxLab reads " + exts + " and DICOM folders)";
}
} // namespace

namespace {
LoadResult loadUnchecked(const std::string& source, const LoadOptions& options) {
  const VolumeFormat format = detectFormat(source);
  LoadResult r;
  if (format == VolumeFormat::Generated) {
    r = loadGenerated(source);
  } else {
    std::error_code ec;
    if (!fs::exists(source, ec)) {
      return failure(source, "no such file or folder");
    }
    if (format == VolumeFormat::Unknown) {
      return failure(source, unsupportedReason(source));
    }
    if (format == VolumeFormat::Dicom) {
      r = loadDicom(source, options);
    } else {
      // Before anything opens the file: a FIFO or device would block, a hostile header would
      // make the reader allocate or crash.
      const HeaderCheck header = checkVolumeHeader(source);
      if (!header.ok) {
        return failure(source, header.reason);
      }
      if (!std::ifstream(source, std::ios::binary)) {
        return failure(source, "permission denied or not a readable file");
      }
      std::string error;
      vtkSmartPointer<vtkAlgorithm> reader = fileReader(format, source, error);
      if (!reader) {
        return failure(source, error);
      }
      r = runReader(reader, source, options, header.bytes);
      if (r.ok) {
        r.volume.displayName = fs::path(source).filename().string();
        if (auto* inv3 = Inv3Reader::SafeDownCast(reader)) {
          r.volume.info.modality = inv3->GetModality();
          r.volume.info.hasWindow = inv3->HasWindow();
          r.volume.info.windowLevel = inv3->GetWindowLevel();
          r.volume.info.windowWidth = inv3->GetWindowWidth();
        }
      }
    }
  }
  if (!r.ok) {
    return r;
  }
  r.volume.source = source;
  r.volume.info.format = formatName(format);
  if (r.volume.info.modality.empty()) {
    r.volume.info.modality = options.modalityHint;
  }
  describeImage(r.volume.image, r.volume.info);
  return r;
}
} // namespace

LoadResult loadVolume(const std::string& source, const LoadOptions& options) {
  // The loader's boundary: nothing a reader throws may reach the caller (a worker thread or the
  // command line), least of all std::bad_alloc from a size the checks did not foresee.
  try {
    return loadUnchecked(source, options);
  } catch (const std::bad_alloc&) {
    return failure(source, "out of memory while reading it");
  } catch (const std::exception& e) {
    return failure(source, std::string("the reader failed: ") + e.what());
  } catch (...) {
    return failure(source, "the reader failed with an unknown exception");
  }
}

} // namespace voxlab
