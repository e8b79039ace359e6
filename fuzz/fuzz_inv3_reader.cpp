// libFuzzer harness: the whole InVesalius reader (Inv3Reader: tar + gzip, main.plist, the raw
// matrix) as the loader runs it, UpdateInformation and Update. The first byte chooses whether the
// rest is gzipped here (the fuzzer then mutates the tar, plist and samples) or written as it is
// (the gzip layer itself), see FuzzGzip.h. A success must be the volume its plist promised.
#include "FuzzFile.h"
#include "FuzzGzip.h"
#include "io/Inv3Reader.h"

#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes = voxlab::fuzz::fileBytes(data, size);
  const std::string path = voxlab::fuzz::writeInput("project.inv3", bytes.data(), bytes.size());
  // One reader for every run (its pipeline objects cost more than a small input's parse);
  // Modified() makes it read the new file under the same name, as opening it again would.
  static vtkNew<voxlab::Inv3Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Modified();
  reader->UpdateInformation();
  if (reader->GetErrorCode() != vtkErrorCode::NoError) return 0;
  reader->Update();
  if (reader->GetErrorCode() != vtkErrorCode::NoError) return 0;
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || dims[0] < 1 || dims[1] < 1 || dims[2] < 1) __builtin_trap();
  const long long voxels = static_cast<long long>(dims[0]) * dims[1] * dims[2];
  if (scalars->GetNumberOfTuples() != voxels || scalars->GetNumberOfComponents() != 1) __builtin_trap();
  // The first and last sample byte must be inside the array (ASan reports it otherwise).
  const auto* first = static_cast<const volatile unsigned char*>(scalars->GetVoidPointer(0));
  const std::size_t sampleBytes = static_cast<std::size_t>(voxels) * static_cast<std::size_t>(scalars->GetDataTypeSize());
  if ((first[0] | first[sampleBytes - 1]) > 255) __builtin_trap();
  return 0;
}
