#pragma once
// Reading rendered pixels back from a render window, and writing them as PNG.
#include <cstdint>
#include <string>
#include <vector>

#include "core/ImageMetrics.h"

class vtkRenderWindow;

namespace voxlab {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels; // RGB, rows bottom to top as OpenGL reads them
};

// The window's current front-buffer image (call after Render()).
RgbImage captureWindow(vtkRenderWindow* window);

// Difference of two captures of the same size (PSNR 0 and maximum error 255 when the sizes
// differ, so a mismatch can never pass as agreement).
core::ImageDifference compare(const RgbImage& a, const RgbImage& b);

// Writes an RGB image as PNG; returns false with a reason in `error`.
bool writePng(const RgbImage& image, const std::string& path, std::string& error);

} // namespace voxlab
