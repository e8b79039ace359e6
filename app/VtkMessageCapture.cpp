#include "VtkMessageCapture.h"

#include <algorithm>
#include <cctype>
#include <mutex>

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

namespace voxlab {
namespace {

thread_local VtkMessageCapture* active = nullptr;

// Installed once; forwards to the window it replaced unless this thread is capturing.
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
    else if (previous) previous->DisplayErrorText(t);
  }
  void DisplayWarningText(const char* t) override {
    if (active) active->add(t ? t : "", false);
    else if (previous) previous->DisplayWarningText(t);
  }
  void DisplayGenericWarningText(const char* t) override {
    if (active) active->add(t ? t : "", false);
    else if (previous) previous->DisplayGenericWarningText(t);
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
