#pragma once
// The validation layer in front of every reader, ours and VTK's. Each check parses the header
// itself (bounded line lengths and counts, strict numbers, checked size products) and refuses
// before any reader allocates: non-positive, non-numeric or huge sizes, data shorter than the
// header promises, non-regular files (FIFOs, devices, links to them), data files outside the
// header's folder, nesting deeper than a small limit, unsupported element types.
#include <cstdint>
#include <string>

namespace voxlab {

struct HeaderCheck {
  bool ok = false;
  std::string reason;      // why not ok: "DimSize -64 is not a positive size"
  std::uint64_t bytes = 0; // the raw volume the header promises (0 when unknown)
};

HeaderCheck headerOk(std::uint64_t bytes);
HeaderCheck headerRefused(std::string reason);

// By the file's extension: .mhd .mha .nrrd .nhdr .nii .nii.gz .vti .vtk are parsed; every other
// file (.fld, .inv3, DICOM files) is checked to be a regular file, its own reader does the rest.
HeaderCheck checkVolumeHeader(const std::string& path);

HeaderCheck checkMetaImageHeader(const std::string& path);
HeaderCheck checkNrrdHeader(const std::string& path);
HeaderCheck checkNiftiHeader(const std::string& path);
HeaderCheck checkVtiHeader(const std::string& path);
HeaderCheck checkLegacyVtkHeader(const std::string& path);

} // namespace voxlab
