#pragma once
// The volume formats VoxLab reads, how a path maps to one, and the file-dialog filters.
#include <string>
#include <vector>

namespace voxlab {

enum class VolumeFormat {
  Fld,         // AVS field, the course format
  MetaImage,   // .mhd / .mha
  Nifti,       // .nii / .nii.gz
  Nrrd,        // .nrrd / .nhdr
  VtkXmlImage, // .vti
  VtkLegacy,   // .vtk structured points
  Inv3,        // InVesalius project
  Dicom,       // a folder (or one file of a series)
  Generated,   // "generated:<field>[:<size>]", made in memory
  Unknown
};

struct FormatInfo {
  VolumeFormat format;
  const char* name;                     // "MetaImage"
  std::vector<const char*> extensions;  // lower case, with the dot: ".mhd"
};
const std::vector<FormatInfo>& volumeFormats();
const char* formatName(VolumeFormat format);

// By extension, or Dicom for a folder / a .dcm file, Generated for a "generated:" spec.
VolumeFormat detectFormat(const std::string& path);

// Filters for a file dialog, e.g. "All volumes (*.fld *.mhd ...)", then one per format.
std::vector<std::string> fileDialogFilters();

} // namespace voxlab
