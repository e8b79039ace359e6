// Controls for the header checks of test_bad_inputs.cpp: legal variants of each format that
// the validation layer must let through to the reader (each was refused by an earlier draft).
#include "VolumeLoader.h"
#include "hostile_files.h"

#include <catch2/catch.hpp>

#include <functional>

using namespace voxlab;
using namespace voxlab::hostile;

TEST_CASE("valid variants pass the header checks and load", "[app][bad-input][valid]") {
  struct Valid {
    const char* what;
    std::string file;
    std::function<void(const fs::path& dir)> make;
    int nx, ny, nz;
  };
  std::string bytes64;
  for (int i = 0; i < 64; ++i) bytes64 += static_cast<char>(i);
  const std::string header = "dimensions 4 4 4\nspacing 1 1 1\norigin 0 0 0\npoint_data 64\n";
  const std::vector<Valid> cases = {
      {"legacy VTK in lower case", "lower.vtk",
       [&](const fs::path& d) {
         write(d / "lower.vtk", "# vtk DataFile Version 3.0\nx\nbinary\ndataset structured_points\n" + header +
                                    "scalars s unsigned_char 1\nlookup_table default\n" + bytes64);
       },
       4, 4, 4},
      {"legacy VTK with COLOR_SCALARS", "color.vtk",
       [&](const fs::path& d) {
         write(d / "color.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET STRUCTURED_POINTS\n" + header +
                                    "COLOR_SCALARS c 1\n" + bytes64);
       },
       4, 4, 4},
      {"VTI with attributes on separate lines", "lines.vti",
       [](const fs::path& d) {
         write(d / "lines.vti", "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n<ImageData\n"
                                " WholeExtent=\"0 1 0 1 0 1\"\n Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
                                "<Piece Extent=\"0 1 0 1 0 1\">\n<PointData Scalars=\"s\">\n<DataArray type=\"Float32\""
                                " Name=\"s\" format=\"ascii\">\n0 1 2 3 4 5 6 7\n</DataArray>\n</PointData>\n</Piece>\n"
                                "</ImageData>\n</VTKFile>\n");
       },
       2, 2, 2},
      {"MetaImage slice pattern", "slices.mhd",
       [&](const fs::path& d) {
         write(d / "slices.mhd", mhd("4 4 4", "slice.%03d 1 4 1"));
         for (int z = 1; z <= 4; ++z) write(d / ("slice.00" + std::to_string(z)), bytes64.substr(0, 16));
       },
       4, 4, 4},
      {"MetaImage data file in a subfolder", "sub.mhd",
       [&](const fs::path& d) {
         fs::create_directories(d / "raw");
         write(d / "sub.mhd", mhd("4 4 4", "raw/sub.raw"));
         write(d / "raw" / "sub.raw", bytes64);
       },
       4, 4, 4},
      {"detached NRRD header", "detached.nhdr",
       [&](const fs::path& d) {
         write(d / "detached.nhdr", nrrd("type: uchar\ndimension: 3\nsizes: 16 2 2\nencoding: raw\ndata file: detached.raw\n"));
         write(d / "detached.raw", bytes64);
       },
       16, 2, 2},
  };
  for (const Valid& v : cases) {
    Folder dir;
    v.make(dir.path);
    const LoadResult r = loadVolume((dir.path / v.file).string());
    INFO(v.what << ": " << r.error);
    REQUIRE(r.ok);
    CHECK(r.volume.info.dims[0] == v.nx);
    CHECK(r.volume.info.dims[1] == v.ny);
    CHECK(r.volume.info.dims[2] == v.nz);
  }
}
