#pragma once
// VTK prints its errors and warnings through vtkOutputWindow, where a load's problems would go
// to stderr and the damaged volume would load anyway. While a VtkMessageCapture lives, what VTK
// prints from this thread is collected instead (other threads, e.g. the UI rendering, keep the
// previous window), so the loader can turn errors and truncation warnings into a refusal.
// Nothing captured reaches stderr: vtkLogger's own echo of each message is routed through a
// callback that skips the capturing thread (VtkMessageCapture.cpp says why).
#include <string>

namespace voxlab {

class VtkMessageCapture {
public:
  VtkMessageCapture();
  ~VtkMessageCapture();
  VtkMessageCapture(const VtkMessageCapture&) = delete;
  VtkMessageCapture& operator=(const VtkMessageCapture&) = delete;

  // The first error, or else the first warning that says data is missing; empty when none.
  // Cleaned of VTK's "ERROR: In file, line N\nvtkX (0x..): " prefix.
  std::string problem() const;

  void add(const std::string& text, bool error); // called by the output window

private:
  VtkMessageCapture* previous_;
  std::string error_;
  std::string truncation_;
};

// Whether a warning says the data is shorter or damaged ("premature end of file", "truncated").
bool isTruncationWarning(const std::string& text);

// VTK's message without its "ERROR: In file, line N\nvtkX (0x..): " prefix and trailing newlines.
std::string cleanVtkMessage(std::string text);

} // namespace voxlab
