#pragma once
// Reader for InVesalius 3 projects (.inv3): a tar.gz whose one folder holds main.plist (an XML
// property list: "matrix" with dtype, filename, shape in z, y, x order; "spacing"; "modality";
// "window_level"/"window_width"; "name") and the raw little-endian sample file it names
// (usually matrix.dat), x fastest. Masks and surfaces in the archive are listed but not loaded.
// Errors are reported with vtkErrorMacro and leave GetErrorCode() != 0.
#include <cstdint>
#include <string>
#include <vector>

#include <vtkImageAlgorithm.h>

namespace voxlab {

class Inv3Reader : public vtkImageAlgorithm {
public:
  static Inv3Reader* New();
  vtkTypeMacro(Inv3Reader, vtkImageAlgorithm) // no ";": ends in "public:", -Wpedantic
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  // Filled by RequestInformation (i.e. after UpdateInformation()).
  const std::string& GetModality() const { return Modality; }
  const std::string& GetPatientName() const { return Name; }
  double GetWindowLevel() const { return WindowLevel; }
  double GetWindowWidth() const { return WindowWidth; }
  bool HasWindow() const { return WindowWidth > 0.0; }
  const std::vector<std::string>& GetSurfaceFiles() const { return SurfaceFiles; }

  static bool CanReadFile(const std::string& path); // gzip magic + ".inv3" extension

protected:
  Inv3Reader();
  ~Inv3Reader() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  Inv3Reader(const Inv3Reader&) = delete;
  void operator=(const Inv3Reader&) = delete;

  std::string FileName;
  std::string Modality;
  std::string Name;
  double WindowLevel = 0.0;
  double WindowWidth = 0.0;
  std::vector<std::string> SurfaceFiles;
  // From main.plist
  int Dims[3] = {0, 0, 0};
  double Spacing[3] = {1, 1, 1};
  int ScalarType = 0;
  std::string MatrixFile;
  std::uint64_t MatrixBytes = 0; // what the shape and dtype promise, checked for overflow

  bool Fail(unsigned long errorCode, const std::string& reason); // vtkErrorMacro; returns false
  bool ParseMainPlist(const std::vector<char>& text);
};

} // namespace voxlab
