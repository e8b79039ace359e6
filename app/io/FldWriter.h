#pragma once
// Writes a single-component uint8 or uint16 vtkImageData as an AVS field (.fld) file in the
// course layout (see FldReader.h). Other scalar types are refused with an error. Used by the
// tests for round trips and by users converting data for the course.
#include <string>

class vtkImageData;

namespace voxlab {

// Returns false with the reason in `error`.
bool writeFld(vtkImageData* image, const std::string& path, std::string& error);

} // namespace voxlab
