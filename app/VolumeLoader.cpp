#include "VolumeLoader.h"

#include "DicomSeries.h"
#include "MemoryBudget.h"
#include "VolumeFormat.h"
#include "VtkMessageCapture.h"
#include "core/AnalyticField.h"
#include "io/CheckedSize.h"
#include "io/FldReader.h"
#include "io/HeaderCheck.h"
#include "io/Inv3Reader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDICOMReader.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageExtractComponents.h>
#include <vtkInformation.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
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

// Collects a reader's error messages (instead of printing them) and turns progress events into
// the caller's callback, aborting the reader when it asks to cancel.
class ReaderWatch {
public:
  ReaderWatch(vtkAlgorithm* reader, const LoadOptions& options) : reader_(reader), options_(options) {
    errors_ = vtkSmartPointer<vtkCallbackCommand>::New();
    errors_->SetClientData(this);
    errors_->SetCallback([](vtkObject*, unsigned long event, void* self, void* text) {
      auto* w = static_cast<ReaderWatch*>(self);
      const bool truncation = event == vtkCommand::WarningEvent && text &&
                              isTruncationWarning(static_cast<const char*>(text));
      if ((event == vtkCommand::ErrorEvent || truncation) && text && w->firstError_.empty()) {
        w->firstError_ = static_cast<const char*>(text);
      }
    });
    reader->AddObserver(vtkCommand::ErrorEvent, errors_);
    reader->AddObserver(vtkCommand::WarningEvent, errors_);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors_);
    reader->GetExecutive()->AddObserver(vtkCommand::WarningEvent, errors_);
    if (options.progress) {
      progress_ = vtkSmartPointer<vtkCallbackCommand>::New();
      progress_->SetClientData(this);
      progress_->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
        auto* w = static_cast<ReaderWatch*>(self);
        if (!w->options_.progress(*static_cast<double*>(data))) {
          w->cancelled_ = true;
          w->reader_->AbortExecuteOn();
        }
      });
      reader->AddObserver(vtkCommand::ProgressEvent, progress_);
    }
  }
  bool cancelled() const { return cancelled_; }
  // The reader's own message, cleaned of VTK's "ERROR: In file, line N\nvtkX (0x..): " prefix.
  std::string error() const { return cleanVtkMessage(firstError_); }

private:
  vtkAlgorithm* reader_;
  const LoadOptions& options_;
  vtkSmartPointer<vtkCallbackCommand> errors_;
  vtkSmartPointer<vtkCallbackCommand> progress_;
  std::string firstError_;
  bool cancelled_ = false;
};

LoadResult failure(const std::string& source, const std::string& reason) {
  LoadResult r;
  r.error = "cannot open '" + source + "': " + reason;
  return r;
}

// The bytes the reader's output will take, from its information pass (extent, scalar type and
// components); false with a reason when the extent is empty or its size overflows.
bool outputBytes(vtkAlgorithm* reader, std::uint64_t& bytes, std::string& why) {
  vtkInformation* info = reader->GetOutputInformation(0);
  int e[6] = {0, -1, 0, -1, 0, -1};
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT())) {
    bytes = 0; // the reader says nothing in advance (e.g. a DICOM series): its data is checked after
    return true;
  }
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), e);
  int type = VTK_DOUBLE, components = 1;
  if (vtkInformation* field = vtkDataObject::GetActiveFieldInformation(
          info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS)) {
    if (field->Has(vtkDataObject::FIELD_ARRAY_TYPE())) type = field->Get(vtkDataObject::FIELD_ARRAY_TYPE());
    if (field->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
      components = field->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS());
  }
  const int typeSize = vtkDataArray::GetDataTypeSize(type);
  const VolumeSize size = volumeSize({static_cast<long long>(e[1]) - e[0] + 1,
                                      static_cast<long long>(e[3]) - e[2] + 1,
                                      static_cast<long long>(e[5]) - e[4] + 1},
                                     components, typeSize > 0 ? typeSize : 8);
  if (!size.ok) {
    why = "its extent " + std::to_string(e[0]) + ".." + std::to_string(e[1]) + " x " +
          std::to_string(e[2]) + ".." + std::to_string(e[3]) + " x " + std::to_string(e[4]) +
          ".." + std::to_string(e[5]) + ": " + size.error;
    return false;
  }
  bytes = size.bytes;
  return true;
}

// Runs a configured reader and checks that it produced a complete single-component image.
// `headerBytes` is what the header check found the volume needs; the reader's own information
// pass is checked against the memory budget too before any voxel is read.
LoadResult runReader(vtkAlgorithm* reader, const std::string& source, const LoadOptions& options,
                     std::uint64_t headerBytes = 0) {
  VtkMessageCapture messages; // what VTK prints during this load becomes the refusal's reason
  ReaderWatch watch(reader, options);
  // The reader's own error first; what its helpers printed (a decompressor, a parser) adds why.
  auto problem = [&]() {
    const std::string own = watch.error(), printed = messages.problem();
    if (own.empty() || printed.empty() || own == printed) return own.empty() ? printed : own;
    return own + " (" + printed + ")";
  };
  reader->UpdateInformation();
  std::string err = problem();
  if (!err.empty() || reader->GetErrorCode() != 0) {
    return failure(source, err.empty() ? "the reader failed without saying why" : err);
  }
  std::uint64_t bytes = 0;
  if (!outputBytes(reader, bytes, err)) {
    return failure(source, err);
  }
  const std::string budget = checkMemoryBudget(std::max(bytes, headerBytes));
  if (!budget.empty()) {
    return failure(source, budget);
  }
  reader->Update();
  LoadResult r;
  if (watch.cancelled()) {
    r.cancelled = true;
    r.error = "loading '" + source + "' was cancelled";
    return r;
  }
  auto* out = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  err = problem();
  if (!err.empty() || reader->GetErrorCode() != 0 || !out) {
    return failure(source, err.empty() ? "the reader failed without saying why" : err);
  }
  int dims[3];
  out->GetDimensions(dims);
  vtkDataArray* scalars = out->GetPointData()->GetScalars();
  const VolumeSize size = volumeSize({dims[0], dims[1], dims[2]});
  const long long expected = static_cast<long long>(size.voxels);
  if (!size.ok || !scalars) {
    return failure(source, "the file holds no voxels");
  }
  if (scalars->GetNumberOfTuples() != expected) {
    return failure(source, "it holds " + std::to_string(scalars->GetNumberOfTuples()) +
                               " voxels where its header promises " + std::to_string(expected));
  }
  r.volume.image = vtkSmartPointer<vtkImageData>::New();
  if (scalars->GetNumberOfComponents() > 1) {
    vtkNew<vtkImageExtractComponents> first;
    first->SetInputData(out);
    first->SetComponents(0);
    first->Update();
    r.volume.image->ShallowCopy(first->GetOutput());
    r.volume.info.note = "component 0 of " + std::to_string(scalars->GetNumberOfComponents()) +
                         " shown";
  } else {
    r.volume.image->ShallowCopy(out); // detaches the data from the reader's pipeline
  }
  r.ok = true;
  return r;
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
