#pragma once
// A bounded walk over a DICOM file's header before vtk-dicom parses it. vtk-dicom allocates each
// element's value by the length the file declares: fuzzing found 1.2 KB files for which it asks
// malloc for 822 MB and 4 GB (a meta element with an unknown VR read as a 4-byte length). The walk
// reads the first kDicomProbeBytes, follows the elements up to the pixel data (meta group in
// explicit little endian, then the transfer syntax's encoding; items and sequences entered, never
// skipped) and refuses a file whose element claims more bytes than the file holds after it.
#include <cstdint>
#include <string>

namespace voxlab {

constexpr std::size_t kDicomProbeBytes = 64 * 1024; // headers end long before this; a longer one is walked this far

// Empty when nothing in the header claims more than the file holds (or the walk reached the
// pixel data, the end of what it read, or a deflated data set); otherwise the reason:
// "element (0002,FFFF) claims 4294967086 bytes, 970 follow it".
std::string dicomHeaderProblem(const std::string& path);

} // namespace voxlab
