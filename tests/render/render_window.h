#pragma once
// One offscreen render window per test process, for tests that render several scenes: a fresh
// vtkRenderWindow per render under Xvfb sometimes lost the X connection or drew one side with
// the previous window's size (fixed-point's image stretched, 16.7 dB against the same scene).
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

namespace voxlab::testing {

inline vtkRenderWindow* sharedRenderWindow() {
  static vtkSmartPointer<vtkRenderWindow> window = [] {
    auto w = vtkSmartPointer<vtkRenderWindow>::New();
    w->SetOffScreenRendering(1);
    w->SetMultiSamples(0);
    return w;
  }();
  return window;
}

} // namespace voxlab::testing
