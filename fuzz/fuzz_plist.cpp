// libFuzzer harness: the XML property-list parser of .inv3 projects (main.plist).
#include "io/PropertyList.h"

#include <cstddef>
#include <cstdint>
#include <string>

#include <vtkObject.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (vtkObject::GlobalWarningDisplayOff(), true);
  (void)quiet;
  voxlab::PlistValue root;
  std::string error;
  if (!voxlab::parsePropertyList(std::string(reinterpret_cast<const char*>(data), size), root, error) &&
      error.empty())
    __builtin_trap();
  return 0;
}
