#include "io/FldReader.h"
#include "io/CheckedSize.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <vtkByteSwap.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

namespace voxlab {

vtkStandardNewMacro(FldReader);

namespace {

// Headers are a few hundred bytes; the cap stops a binary file from being scanned whole.
constexpr std::size_t kMaxHeader = 64 * 1024;

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool parsePositive(const std::string& text, int& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (*end != '\0' || v < 1 || v > INT_MAX) return false;
  out = static_cast<int>(v);
  return true;
}

} // namespace

FldReader::FldReader() {
  SetNumberOfInputPorts(0);
  SetNumberOfOutputPorts(1);
}

void FldReader::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << FileName << "\n";
}

bool FldReader::CanReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[5] = {};
  return in.read(sig, 5) && std::string(sig, 5) == "# AVS";
}

int FldReader::FillOutputPortInformation(int, vtkInformation* info) {
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
  return 1;
}

bool FldReader::Fail(unsigned long errorCode, const std::string& reason) {
  vtkErrorMacro(<< "Cannot read AVS field file '" << FileName << "': " << reason);
  SetErrorCode(errorCode);
  return false;
}

bool FldReader::ReadHeader(Header& header) {
  header = Header();
  if (FileName.empty()) return Fail(vtkErrorCode::NoFileNameError, "no file name set");
  std::ifstream in(FileName, std::ios::binary);
  if (!in) return Fail(vtkErrorCode::CannotOpenFileError, "cannot open the file");

  std::string text;
  std::size_t end = std::string::npos;
  char buf[4096];
  while (end == std::string::npos && text.size() < kMaxHeader && in) {
    in.read(buf, sizeof buf);
    // Search from one byte back so a "\f\f" split across reads is still found.
    const std::size_t from = text.empty() ? 0 : text.size() - 1;
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    end = text.find("\f\f", from);
  }
  if (text.compare(0, 5, "# AVS") != 0)
    return Fail(vtkErrorCode::UnrecognizedFileTypeError,
                "missing the '# AVS field file' signature on the first line");
  if (end == std::string::npos)
    return Fail(vtkErrorCode::FileFormatError,
                "no \\f\\f (two form feeds) separating the header from the data");
  header.dataOffset = static_cast<long long>(end) + 2;

  std::map<std::string, std::string> keys;
  std::istringstream lines(text.substr(0, end));
  std::string line;
  while (std::getline(lines, line)) {
    line = line.substr(0, line.find('#'));
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    keys[lower(trim(line.substr(0, eq)))] = trim(line.substr(eq + 1));
  }
  auto value = [&](const std::string& k) { return keys.count(k) ? keys[k] : std::string(); };

  if (value("ndim").empty()) return Fail(vtkErrorCode::FileFormatError, "missing ndim");
  if (value("ndim") != "3")
    return Fail(vtkErrorCode::FileFormatError, "ndim=" + value("ndim") + " (only ndim=3)");
  for (int i = 0; i < 3; ++i) {
    const std::string k = "dim" + std::to_string(i + 1);
    if (!keys.count(k)) return Fail(vtkErrorCode::FileFormatError, "missing " + k);
    if (!parsePositive(value(k), header.dims[i]))
      return Fail(vtkErrorCode::FileFormatError, "invalid " + k + "=" + value(k));
  }
  if (keys.count("veclen") && value("veclen") != "1")
    return Fail(vtkErrorCode::FileFormatError,
                "veclen=" + value("veclen") + " (only single-component data, veclen=1)");
  if (keys.count("field") && lower(value("field")) != "uniform")
    return Fail(vtkErrorCode::FileFormatError,
                "unsupported field type '" + value("field") + "' (only uniform)");
  const std::string data = lower(value("data"));
  if (data.empty()) return Fail(vtkErrorCode::FileFormatError, "missing data type (data=)");
  if (data == "byte") {
    header.scalarType = VTK_UNSIGNED_CHAR;
  } else if (data == "short") {
    header.scalarType = VTK_UNSIGNED_SHORT;
  } else {
    return Fail(vtkErrorCode::FileFormatError,
                "unsupported data type '" + value("data") + "' (byte or short)");
  }

  // Three int dims can overflow even 64 bits (2^93): the checked product refuses that.
  const VolumeSize size = volumeSize({header.dims[0], header.dims[1], header.dims[2]}, 1,
                                     header.scalarType == VTK_UNSIGNED_SHORT ? 2 : 1);
  if (!size.ok) return Fail(vtkErrorCode::FileFormatError, "dimensions too large: " + size.error);
  const std::uint64_t bytes = size.bytes;
  std::error_code ec;
  const std::uintmax_t fileSize = std::filesystem::file_size(FileName, ec);
  const std::uint64_t offset = static_cast<std::uint64_t>(header.dataOffset);
  if (ec || fileSize < offset + bytes) {
    const std::uint64_t have = (!ec && fileSize > offset) ? fileSize - offset : 0;
    return Fail(vtkErrorCode::PrematureEndOfFileError,
                "truncated data: " + std::to_string(have) + " bytes after the header, expected " +
                    std::to_string(bytes));
  }
  return true;
}

int FldReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                  vtkInformationVector* outputVector) {
  SetErrorCode(vtkErrorCode::NoError);
  // A failure below must not leave the previous file's volume looking current.
  vtkImageData::GetData(outputVector)->Initialize();
  if (!ReadHeader(Parsed)) return 0;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = {0, Parsed.dims[0] - 1, 0, Parsed.dims[1] - 1, 0, Parsed.dims[2] - 1};
  const double spacing[3] = {1, 1, 1};
  const double origin[3] = {0, 0, 0};
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, Parsed.scalarType, 1);
  return 1;
}

int FldReader::RequestData(vtkInformation*, vtkInformationVector**,
                           vtkInformationVector* outputVector) {
  SetErrorCode(vtkErrorCode::NoError);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  std::ifstream in(FileName, std::ios::binary);
  in.seekg(Parsed.dataOffset);
  if (!in) return Fail(vtkErrorCode::CannotOpenFileError, "cannot open the file");

  output->SetExtent(0, Parsed.dims[0] - 1, 0, Parsed.dims[1] - 1, 0, Parsed.dims[2] - 1);
  output->SetSpacing(1, 1, 1);
  output->SetOrigin(0, 0, 0);
  output->AllocateScalars(Parsed.scalarType, 1);
  auto* dst = static_cast<char*>(output->GetScalarPointer());
  if (!dst) {
    output->Initialize();
    return Fail(vtkErrorCode::UnknownError, "out of memory");
  }
  output->GetPointData()->GetScalars()->SetName("scalars");

  const std::size_t elem = Parsed.scalarType == VTK_UNSIGNED_SHORT ? 2 : 1;
  const std::size_t sliceValues =
      static_cast<std::size_t>(Parsed.dims[0]) * static_cast<std::size_t>(Parsed.dims[1]);
  for (int z = 0; z < Parsed.dims[2]; ++z) {
    char* slice = dst + static_cast<std::size_t>(z) * sliceValues * elem;
    in.read(slice, static_cast<std::streamsize>(sliceValues * elem));
    if (static_cast<std::size_t>(in.gcount()) != sliceValues * elem) {
      output->Initialize();
      return Fail(vtkErrorCode::PrematureEndOfFileError,
                  "truncated data in slice " + std::to_string(z));
    }
    if (elem == 2) vtkByteSwap::Swap2LERange(slice, sliceValues); // no-op on little-endian hosts
    UpdateProgress(static_cast<double>(z + 1) / Parsed.dims[2]);
    if (GetAbortExecute()) {
      output->Initialize(); // a partial volume would look like valid data
      return 1;
    }
  }
  return 1;
}

} // namespace voxlab
