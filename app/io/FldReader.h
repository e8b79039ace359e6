#pragma once
// Reader for the AVS field (.fld) files of the TU/e 2IMV20 course data sets.
// Format: a first line "# AVS field file", ASCII "key=value" lines ('#' starts a comment) with
// ndim=3, dim1..dim3, nspace, veclen=1, data=byte|short, field=uniform, then two form-feed
// bytes (\f\f) and the raw samples, x fastest. byte is uint8; short is 16-bit little-endian
// and, as in both course readers, unsigned. Errors are reported with vtkErrorMacro (so an
// ErrorEvent observer sees them) and leave an empty output with GetErrorCode() != 0.
#include <string>

#include <vtkImageAlgorithm.h>

namespace voxlab {

class FldReader : public vtkImageAlgorithm {
public:
  static FldReader* New();
  vtkTypeMacro(FldReader, vtkImageAlgorithm) // no ";": ends in "public:", -Wpedantic
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  // True when the file starts with the AVS field signature.
  static bool CanReadFile(const std::string& path);

protected:
  FldReader();
  ~FldReader() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  FldReader(const FldReader&) = delete;
  void operator=(const FldReader&) = delete;

  struct Header {
    int dims[3] = {0, 0, 0};
    int scalarType = 0;       // VTK_UNSIGNED_CHAR or VTK_UNSIGNED_SHORT
    long long dataOffset = 0; // first byte after "\f\f"
  };
  bool ReadHeader(Header& header); // reports its own errors
  bool Fail(unsigned long errorCode, const std::string& reason); // vtkErrorMacro; returns false

  std::string FileName;
  Header Parsed;
};

} // namespace voxlab
