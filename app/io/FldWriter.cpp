#include "io/FldWriter.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include <vtkByteSwap.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

namespace voxlab {

bool writeFld(vtkImageData* image, const std::string& path, std::string& error) {
  error.clear();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars) {
    error = "the image has no point scalars";
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1) {
    error = "only single-component images can be written (veclen=1), this one has " +
            std::to_string(scalars->GetNumberOfComponents()) + " components";
    return false;
  }
  const int type = scalars->GetDataType();
  if (type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT) {
    error = std::string("unsupported scalar type ") + scalars->GetDataTypeAsString() +
            ": the course format holds only unsigned char (byte) or unsigned short (short)";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 ||
      scalars->GetNumberOfTuples() !=
          static_cast<vtkIdType>(dims[0]) * static_cast<vtkIdType>(dims[1]) * dims[2]) {
    error = "the image's scalars do not match its dimensions";
    return false;
  }

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    error = "cannot create " + path + ": " + std::strerror(errno);
    return false;
  }
  // Same layout and comments as the course files, so their readers accept ours.
  out << "# AVS field file\n"
      << "# written by VoxLab\n"
      << "ndim=3\t\t# number of dimensions in the field\n"
      << "dim1=" << dims[0] << "\t\t# dimension of axis 1\n"
      << "dim2=" << dims[1] << "\t\t# dimension of axis 2\n"
      << "dim3=" << dims[2] << "\t\t# dimension of axis 3\n"
      << "nspace=3\t\t# number of physical coordinates per point\n"
      << "veclen=1\t\t# number of components at each point\n"
      << "data=" << (type == VTK_UNSIGNED_CHAR ? "byte" : "short")
      << "\t\t# data type (byte, short)\n"
      << "field=uniform\t# field type (uniform, rectilinear, irregular)\n"
      << "\f\f";

  // vtkImageData memory is already x fastest, then y, then z.
  const std::size_t elem = type == VTK_UNSIGNED_SHORT ? 2 : 1;
  const std::size_t slice = static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]);
  const char* src = static_cast<const char*>(scalars->GetVoidPointer(0));
  std::vector<char> buffer(slice * elem);
  for (int z = 0; z < dims[2] && out; ++z) {
    std::memcpy(buffer.data(), src + static_cast<std::size_t>(z) * slice * elem, buffer.size());
    if (elem == 2) vtkByteSwap::Swap2LERange(buffer.data(), slice); // file is little-endian
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  }
  out.close();
  if (!out) {
    error = "writing " + path + " failed: " + std::strerror(errno);
    return false;
  }
  return true;
}

} // namespace voxlab
