#include "VtkMessageCapture.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <mutex>

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

namespace voxlab {
namespace {

thread_local VtkMessageCapture* active = nullptr;

// VTK 9.1 reports an error or warning twice: vtkLogger prints it to stderr first (the
// "(0.012s) [main thread] vtkXMLParser.cxx:379 ERR|" lines), then the output window gets it.
// Replacing the window alone therefore captured a load's messages but still echoed them. So the
// logger's own stderr output is turned off and a logger callback prints instead, for every
// thread except one that is capturing: what another thread logs still reaches stderr as before.
void printUnlessCapturing(void*, const vtkLogger::Message& m) {
  if (active) return; // this thread's capture has it through the output window
  std::fprintf(stderr, "%s%s%s%s\n", m.preamble, m.indentation, m.prefix, m.message);
}

// Installed once; errors and warnings are this thread's capture's, or already printed by the
// logger callback above. Plain text and debug output go to the window it replaced.
class CaptureOutputWindow : public vtkOutputWindow {
public:
  static CaptureOutputWindow* New();
  vtkTypeMacro(CaptureOutputWindow, vtkOutputWindow)
  vtkSmartPointer<vtkOutputWindow> previous;

  void DisplayText(const char* t) override {
    if (active) active->add(t ? t : "", false);
    else if (previous) previous->DisplayText(t);
  }
  void DisplayErrorText(const char* t) override {
    if (active) active->add(t ? t : "", true);
    else if (!vtkLogger::IsEnabled() && previous) previous->DisplayErrorText(t); // no logger echo
  }
  void DisplayWarningText(const char* t) override {
    if (active) active->add(t ? t : "", false);
    else if (!vtkLogger::IsEnabled() && previous) previous->DisplayWarningText(t); // no logger echo
  }
  void DisplayGenericWarningText(const char* t) override {
    if (active) active->add(t ? t : "", false);
    else if (!vtkLogger::IsEnabled() && previous) previous->DisplayGenericWarningText(t); // no logger echo
  }

protected:
  CaptureOutputWindow() = default;
};
vtkStandardNewMacro(CaptureOutputWindow);

void installOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    vtkNew<CaptureOutputWindow> window;
    window->previous = vtkOutputWindow::GetInstance();
    vtkOutputWindow::SetInstance(window);
    // INFO: the level the logger printed at before (its default), errors and warnings included.
    vtkLogger::AddCallback("voxlab-stderr", printUnlessCapturing, nullptr, vtkLogger::VERBOSITY_INFO);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  });
}

bool containsNoCase(const std::string& text, const char* word) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return t.find(word) != std::string::npos;
}
} // namespace

VtkMessageCapture::VtkMessageCapture() : previous_(active) {
  installOnce();
  active = this;
}

VtkMessageCapture::~VtkMessageCapture() { active = previous_; }

void VtkMessageCapture::add(const std::string& text, bool error) {
  if (error && error_.empty()) error_ = cleanVtkMessage(text);
  if (!error && truncation_.empty() && isTruncationWarning(text)) truncation_ = cleanVtkMessage(text);
}

std::string VtkMessageCapture::problem() const { return error_.empty() ? truncation_ : error_; }

bool isTruncationWarning(const std::string& text) {
  for (const char* w : {"truncat", "premature", "end of file", "not enough", "short read",
                        "could not read", "unable to read", "failed to read", "error reading",
                        "fewer", "incomplete"}) {
    if (containsNoCase(text, w)) return true;
  }
  return false;
}

std::string cleanVtkMessage(std::string e) {
  const auto colon = e.find("): ");
  if (colon != std::string::npos) e = e.substr(colon + 3);
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  return e;
}

} // namespace voxlab
