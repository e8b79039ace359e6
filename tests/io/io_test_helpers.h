#pragma once
// Shared by the reader tests: quiet error capture and self-cleaning temporary folders.
#include <filesystem>
#include <string>
#include <unistd.h>

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>

namespace voxlab::test {

// Collects vtkErrorMacro output so failing reads stay quiet and the reason can be checked.
class ErrorSink : public vtkCommand {
public:
  static ErrorSink* New() { return new ErrorSink; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    text += data ? static_cast<const char*>(data) : "?";
  }
  // The executive adds its own "returned failure" error after a failed request.
  void watch(vtkAlgorithm* a) {
    a->AddObserver(vtkCommand::ErrorEvent, this);
    a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  }
  std::string text;
};

// Runs a reader on `path` with its errors collected in `errors` (for INFO on failure).
template <class Reader> void readQuietly(Reader* reader, ErrorSink* errors, const std::string& path) {
  errors->watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
}

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix) {
    static int counter = 0;
    path = std::filesystem::temp_directory_path() /
           (prefix + std::to_string(getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

} // namespace voxlab::test
