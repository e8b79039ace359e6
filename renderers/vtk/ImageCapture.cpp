#include "vtk/ImageCapture.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cstring>
#include <fstream>

namespace voxlab {

RgbImage captureWindow(vtkRenderWindow* window) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  RgbImage out;
  out.width = dims[0];
  out.height = dims[1];
  out.pixels.resize(static_cast<std::size_t>(dims[0]) * dims[1] * 3);
  std::memcpy(out.pixels.data(), img->GetScalarPointer(), out.pixels.size());
  return out;
}

core::ImageDifference compare(const RgbImage& a, const RgbImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) {
    core::ImageDifference d;
    d.maxAbsError = 255;
    d.meanSquaredError = 255.0 * 255.0;
    return d;
  }
  return core::compareImages(a.pixels.data(), b.pixels.data(), a.pixels.size() / 3, 3, 3);
}

bool writePng(const RgbImage& image, const std::string& path, std::string& error) {
  {
    std::ofstream probe(path, std::ios::binary | std::ios::app);
    if (!probe) {
      error = "cannot write '" + path + "'";
      return false;
    }
  }
  vtkNew<vtkImageData> img;
  img->SetDimensions(image.width, image.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(img->GetScalarPointer(), image.pixels.data(), image.pixels.size());
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(img);
  writer->Write();
  if (writer->GetErrorCode() != 0) {
    error = "writing PNG '" + path + "' failed";
    return false;
  }
  return true;
}

} // namespace voxlab
