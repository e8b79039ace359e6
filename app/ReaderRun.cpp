#include "ReaderRun.h"

#include "MemoryBudget.h"
#include "VtkMessageCapture.h"
#include "io/CheckedSize.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkImageExtractComponents.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>

namespace voxlab {
namespace {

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
} // namespace

LoadResult loadFailure(const std::string& source, const std::string& reason) {
  LoadResult r;
  r.error = "cannot open '" + source + "': " + reason;
  return r;
}

LoadResult runReader(vtkAlgorithm* reader, const std::string& source, const LoadOptions& options,
                     std::uint64_t headerBytes) {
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
    return loadFailure(source, err.empty() ? "the reader failed without saying why" : err);
  }
  std::uint64_t bytes = 0;
  if (!outputBytes(reader, bytes, err)) {
    return loadFailure(source, err);
  }
  const std::string budget = checkMemoryBudget(std::max(bytes, headerBytes));
  if (!budget.empty()) {
    return loadFailure(source, budget);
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
    return loadFailure(source, err.empty() ? "the reader failed without saying why" : err);
  }
  int dims[3];
  out->GetDimensions(dims);
  vtkDataArray* scalars = out->GetPointData()->GetScalars();
  const VolumeSize size = volumeSize({dims[0], dims[1], dims[2]});
  const long long expected = static_cast<long long>(size.voxels);
  if (!size.ok || !scalars) {
    return loadFailure(source, "the file holds no voxels");
  }
  if (scalars->GetNumberOfTuples() != expected) {
    return loadFailure(source, "it holds " + std::to_string(scalars->GetNumberOfTuples()) +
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

} // namespace voxlab
