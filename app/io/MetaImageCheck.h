#pragma once
// VTK's MetaImage reader reports a truncated data file only on stderr and returns a volume with
// garbage past the end. This check reads the header itself and compares the data file's size
// with what the header promises, before the reader runs.
#include <string>

namespace voxlab {

// Empty when the data is complete or the layout is one the check cannot judge (compressed data,
// per-slice file lists); otherwise the reason, e.g. "truncated data: 1000 of 524288 bytes".
std::string checkMetaImageData(const std::string& headerPath);

} // namespace voxlab
