// libFuzzer harness: the .fld reader (our header parser and its size checks) on a file.
#include "FuzzFile.h"
#include "io/FldReader.h"

#include <vtkImageData.h>
#include <vtkNew.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = voxlab::fuzz::writeInput("volume.fld", data, size);
  vtkNew<voxlab::FldReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return 0;
}
