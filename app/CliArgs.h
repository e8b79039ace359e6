#pragma once
// Internal to the command line (Cli.cpp, CliRender.cpp): reading flags and their values, and the
// numbers and sizes they carry. Errors are sentences naming the flag and the bad value.
#include <optional>
#include <string>
#include <vector>

namespace voxlab::cli {

struct ArgReader {
  const std::vector<std::string>& args;
  std::size_t i = 0;
  std::string error;

  bool done() const { return i >= args.size(); }
  const std::string& flag() const { return args[i]; }
  std::optional<std::string> value(const std::string& flag) {
    if (i + 1 >= args.size()) {
      error = flag + " needs a value";
      return std::nullopt;
    }
    return args[++i];
  }
  bool number(const std::string& flag, double& out);
};

bool parseNumbers(const std::string& s, std::vector<double>& out); // "1,0,0,20"
bool parseSize(const std::string& s, int& w, int& h);              // "800x600", both > 0

// Prints "voxlab: MESSAGE" on stderr and returns 2, the exit code of bad arguments.
int fail(const std::string& message);

} // namespace voxlab::cli
