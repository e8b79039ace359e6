#pragma once
// Runs one configured VTK reader for loadVolume: its information pass first (extent, type,
// components) against the memory budget, then the read, with its errors, its progress and what
// VTK prints meanwhile (VtkMessageCapture) turned into the result. Checks that the output is a
// complete image and keeps component 0 of a multi-component one.
#include <cstdint>
#include <string>

#include "VolumeLoader.h"

class vtkAlgorithm;

namespace voxlab {

// "cannot open 'SOURCE': REASON"
LoadResult loadFailure(const std::string& source, const std::string& reason);

// `headerBytes` is what the header check found the volume needs (0: unknown).
LoadResult runReader(vtkAlgorithm* reader, const std::string& source, const LoadOptions& options,
                     std::uint64_t headerBytes = 0);

} // namespace voxlab
