#include "io/Inv3Reader.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <vtkByteSwap.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include "io/CheckedSize.h"
#include "io/PropertyList.h"
#include "io/TarGzArchive.h"

namespace voxlab {

vtkStandardNewMacro(Inv3Reader);

namespace {

// main.plist is a few kilobytes; a member claiming more is not a project file.
constexpr std::uint64_t kMaxPlistBytes = 16u << 20;

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// InVesalius stores numpy's dtype names; the samples are little-endian whatever the name says.
int scalarTypeFor(const std::string& dtype) {
  if (dtype == "int16") return VTK_SHORT;
  if (dtype == "uint16") return VTK_UNSIGNED_SHORT;
  if (dtype == "uint8") return VTK_UNSIGNED_CHAR;
  if (dtype == "int8") return VTK_SIGNED_CHAR;
  if (dtype == "float32") return VTK_FLOAT;
  if (dtype == "float64") return VTK_DOUBLE;
  return 0;
}

unsigned long archiveErrorCode(const std::string& reason) {
  if (reason.rfind("cannot open", 0) == 0) return vtkErrorCode::CannotOpenFileError;
  if (reason.find("truncated") != std::string::npos) return vtkErrorCode::PrematureEndOfFileError;
  return vtkErrorCode::FileFormatError;
}

} // namespace

Inv3Reader::Inv3Reader() {
  SetNumberOfInputPorts(0);
  SetNumberOfOutputPorts(1);
}

void Inv3Reader::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << FileName << "\n"
     << indent << "Modality: " << Modality << "\n"
     << indent << "Dimensions: " << Dims[0] << " " << Dims[1] << " " << Dims[2] << "\n";
}

bool Inv3Reader::CanReadFile(const std::string& path) {
  if (path.size() < 5) return false;
  std::string ext = path.substr(path.size() - 5);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return ext == ".inv3" && in && magic[0] == 0x1f && magic[1] == 0x8b;
}

int Inv3Reader::FillOutputPortInformation(int, vtkInformation* info) {
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
  return 1;
}

bool Inv3Reader::Fail(unsigned long errorCode, const std::string& reason) {
  vtkErrorMacro(<< "Cannot read InVesalius project '" << FileName << "': " << reason);
  SetErrorCode(errorCode);
  return false;
}

bool Inv3Reader::ParseMainPlist(const std::vector<char>& text) {
  PlistValue root;
  std::string error;
  if (!parsePropertyList(std::string(text.begin(), text.end()), root, error))
    return Fail(vtkErrorCode::FileFormatError, "main.plist: " + error);
  const PlistValue* matrix = root.get("matrix");
  if (!matrix || matrix->kind != PlistValue::Kind::Dict)
    return Fail(vtkErrorCode::FileFormatError, "main.plist has no matrix dict");

  const PlistValue* dtype = matrix->get("dtype");
  ScalarType = dtype ? scalarTypeFor(dtype->text) : 0;
  if (!ScalarType)
    return Fail(vtkErrorCode::FileFormatError,
                "unsupported matrix dtype '" + (dtype ? dtype->text : std::string()) +
                    "' (int16, uint16, uint8, int8, float32, float64)");
  const PlistValue* file = matrix->get("filename");
  if (!file || file->kind != PlistValue::Kind::String || baseName(file->text).empty())
    return Fail(vtkErrorCode::FileFormatError, "main.plist names no matrix filename");
  MatrixFile = baseName(file->text);

  const PlistValue* shape = matrix->get("shape");
  if (!shape || shape->kind != PlistValue::Kind::Array || shape->items.size() != 3)
    return Fail(vtkErrorCode::FileFormatError, "matrix shape is not an array of 3 sizes");
  for (int i = 0; i < 3; ++i) {
    const PlistValue& n = shape->items[2 - i]; // shape is z, y, x
    if (!n.isNumber() || n.number < 1 || n.number > INT_MAX || std::floor(n.number) != n.number)
      return Fail(vtkErrorCode::FileFormatError, "invalid matrix shape");
    Dims[i] = static_cast<int>(n.number);
  }
  const VolumeSize size = volumeSize({Dims[0], Dims[1], Dims[2]}, 1,
                                     vtkDataArray::GetDataTypeSize(ScalarType));
  if (!size.ok) return Fail(vtkErrorCode::FileFormatError, "invalid matrix shape: " + size.error);
  MatrixBytes = size.bytes;
  if (const PlistValue* spacing = root.get("spacing")) {
    if (spacing->kind != PlistValue::Kind::Array || spacing->items.size() != 3)
      return Fail(vtkErrorCode::FileFormatError, "spacing is not an array of 3 numbers");
    for (int i = 0; i < 3; ++i) {
      const PlistValue& s = spacing->items[i];
      if (!s.isNumber() || !(s.number > 0) || !std::isfinite(s.number))
        return Fail(vtkErrorCode::FileFormatError, "spacing must be positive numbers");
      Spacing[i] = s.number;
    }
  }
  auto textOf = [&](const char* key) {
    const PlistValue* v = root.get(key);
    return v && v->kind == PlistValue::Kind::String ? v->text : std::string();
  };
  auto numberOf = [&](const char* key) {
    const PlistValue* v = root.get(key);
    return v && v->isNumber() ? v->number : 0.0;
  };
  Modality = textOf("modality");
  Name = textOf("name");
  WindowLevel = numberOf("window_level");
  WindowWidth = numberOf("window_width");
  if (const PlistValue* surfaces = root.get("surfaces")) {
    // Keys are "0", "1", ...: order them as numbers so "10" follows "9".
    std::vector<std::pair<long, std::string>> list;
    for (const auto& [key, value] : surfaces->entries)
      if (value.kind == PlistValue::Kind::String)
        list.emplace_back(std::strtol(key.c_str(), nullptr, 10), value.text);
    std::stable_sort(list.begin(), list.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& item : list) SurfaceFiles.push_back(item.second);
  }
  return true;
}

int Inv3Reader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                   vtkInformationVector* outputVector) {
  SetErrorCode(vtkErrorCode::NoError);
  // A failure below must not leave the previous file's volume looking current.
  vtkImageData::GetData(outputVector)->Initialize();
  Modality.clear();
  Name.clear();
  WindowLevel = WindowWidth = 0.0;
  SurfaceFiles.clear();
  std::fill(Dims, Dims + 3, 0);
  std::fill(Spacing, Spacing + 3, 1.0);
  ScalarType = 0;
  MatrixFile.clear();
  MatrixBytes = 0;
  if (FileName.empty()) return Fail(vtkErrorCode::NoFileNameError, "no file name set");

  // Stop right after main.plist: the sample file can be hundreds of megabytes further on.
  TarGzArchive archive;
  archive.setMaxKeptBytes(kMaxPlistBytes);
  const bool ok = archive.read(
      FileName, [](const TarEntry& e) { return baseName(e.name) == "main.plist"; },
      [&archive](double) { return archive.find("main.plist") == nullptr; });
  const std::vector<char>* plist = archive.find("main.plist");
  if (!plist) {
    if (!ok) return Fail(archiveErrorCode(archive.error()), archive.error());
    return Fail(vtkErrorCode::FileFormatError, "the archive holds no main.plist");
  }
  if (!ParseMainPlist(*plist)) return 0;

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = {0, Dims[0] - 1, 0, Dims[1] - 1, 0, Dims[2] - 1};
  const double origin[3] = {0, 0, 0};
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, ScalarType, 1);
  return 1;
}

int Inv3Reader::RequestData(vtkInformation*, vtkInformationVector**,
                            vtkInformationVector* outputVector) {
  SetErrorCode(vtkErrorCode::NoError);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();

  // Decompression is most of the work, so it gets most of the progress range.
  constexpr double kStreamShare = 0.8;
  TarGzArchive archive;
  archive.setMaxKeptBytes(MatrixBytes); // a member claiming more is refused before it is read
  const bool ok = archive.read(
      FileName, [this](const TarEntry& e) { return baseName(e.name) == MatrixFile; },
      [this, &archive](double f) {
        UpdateProgress(kStreamShare * f);
        return !GetAbortExecute() && archive.find(MatrixFile) == nullptr;
      });
  if (GetAbortExecute()) return 1; // cancelled by the user: empty output, not an error
  const std::vector<char>* data = archive.find(MatrixFile);
  if (!data) {
    if (!ok) return Fail(archiveErrorCode(archive.error()), archive.error());
    return Fail(vtkErrorCode::FileFormatError, "the archive holds no " + MatrixFile);
  }
  const std::uint64_t elem = static_cast<std::uint64_t>(vtkDataArray::GetDataTypeSize(ScalarType));
  const VolumeSize size = volumeSize({Dims[0], Dims[1], Dims[2]}, 1, static_cast<long long>(elem));
  if (!size.ok) return Fail(vtkErrorCode::FileFormatError, "invalid matrix shape: " + size.error);
  const std::uint64_t expected = size.bytes;
  if (data->size() != expected)
    return Fail(vtkErrorCode::FileFormatError, MatrixFile + " holds " +
                                                   std::to_string(data->size()) +
                                                   " bytes, expected " + std::to_string(expected));

  output->SetExtent(0, Dims[0] - 1, 0, Dims[1] - 1, 0, Dims[2] - 1);
  output->SetSpacing(Spacing);
  output->SetOrigin(0, 0, 0);
  output->AllocateScalars(ScalarType, 1);
  auto* dst = static_cast<char*>(output->GetScalarPointer());
  if (!dst) {
    output->Initialize();
    return Fail(vtkErrorCode::UnknownError, "out of memory");
  }
  output->GetPointData()->GetScalars()->SetName("scalars");
  // Raw order is kept (x fastest, slices as stored), no flip.
  const std::size_t sliceValues = static_cast<std::size_t>(Dims[0]) * Dims[1];
  const std::size_t sliceBytes = sliceValues * static_cast<std::size_t>(elem);
  for (int z = 0; z < Dims[2]; ++z) {
    char* slice = dst + static_cast<std::size_t>(z) * sliceBytes;
    std::memcpy(slice, data->data() + static_cast<std::size_t>(z) * sliceBytes, sliceBytes);
    if (elem == 2) vtkByteSwap::Swap2LERange(slice, sliceValues); // no-ops on little-endian
    if (elem == 4) vtkByteSwap::Swap4LERange(slice, sliceValues);
    if (elem == 8) vtkByteSwap::Swap8LERange(slice, sliceValues);
    UpdateProgress(kStreamShare + (1.0 - kStreamShare) * (z + 1) / Dims[2]);
    if (GetAbortExecute()) {
      output->Initialize();
      return 1;
    }
  }
  return 1;
}

} // namespace voxlab
