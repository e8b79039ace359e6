#pragma once
// The headless command line: `voxlab info FILE` and `voxlab render ...`. Each returns the
// process exit code and prints errors to stderr; nothing here needs a Qt application object.
#include <string>
#include <vector>

namespace voxlab {

int runInfoCommand(const std::vector<std::string>& args);
int runRenderCommand(const std::vector<std::string>& args);
std::string usageText();

} // namespace voxlab
