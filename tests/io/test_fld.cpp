#include <catch2/catch.hpp>

#include "../test_skip.h"

#include "io_test_helpers.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include "io/FldReader.h"
#include "io/FldWriter.h"

namespace fs = std::filesystem;
using voxlab::writeFld;

namespace {

using voxlab::test::ErrorSink;

// One temporary folder per test, removed afterwards.
struct TempDir : voxlab::test::TempDir {
  TempDir() : voxlab::test::TempDir("voxlab_fld_") {}
};

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Distinct values; the short ones exceed 32767 so a signed read would show up.
double expectedValue(int type, int x, int y, int z) {
  const int i = x + 5 * y + 20 * z;
  return type == VTK_UNSIGNED_CHAR ? 3 + 4 * i : 40000 + 300 * i + (i % 7);
}

vtkSmartPointer<vtkImageData> makeVolume(int type) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 4, 3);
  image->AllocateScalars(type, 1);
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 5; ++x)
        image->SetScalarComponentFromDouble(x, y, z, 0, expectedValue(type, x, y, z));
  return image;
}

const std::string kGoodHeader = "# AVS field file\nndim=3\ndim1=5\ndim2=4\ndim3=3\nnspace=3\n"
                                "veclen=1\ndata=short\nfield=uniform\n\f\f";

} // namespace

TEST_CASE("writeFld and FldReader round-trip byte and short volumes", "[io][fld]") {
  const int type = GENERATE(VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT);
  TempDir dir;
  const std::string path = dir.file("volume.fld");
  std::string error;
  REQUIRE(writeFld(makeVolume(type), path, error));
  CHECK(error.empty());
  CHECK(voxlab::FldReader::CanReadFile(path));
  // Header, "\f\f", then exactly the samples.
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t ff = bytes.find("\f\f");
  REQUIRE(ff != std::string::npos);
  CHECK(bytes.size() - ff - 2 == 60u * (type == VTK_UNSIGNED_SHORT ? 2 : 1));

  vtkNew<voxlab::FldReader> reader;
  vtkNew<ErrorSink> errors;
  voxlab::test::readQuietly(reader.GetPointer(), errors.GetPointer(), path);
  INFO(errors->text);
  REQUIRE(reader->GetErrorCode() == vtkErrorCode::NoError);
  vtkImageData* out = reader->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  CHECK(dims[0] == 5);
  CHECK(dims[1] == 4);
  CHECK(dims[2] == 3);
  CHECK(out->GetScalarType() == type);
  CHECK(out->GetNumberOfScalarComponents() == 1);
  CHECK(out->GetSpacing()[0] == 1.0);
  CHECK(out->GetOrigin()[2] == 0.0);
  int mismatches = 0;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 5; ++x)
        if (out->GetScalarComponentAsDouble(x, y, z, 0) != expectedValue(type, x, y, z))
          ++mismatches;
  CHECK(mismatches == 0);
  // Little-endian on disk: first sample 40000 = 0x9C40.
  if (type == VTK_UNSIGNED_SHORT) {
    CHECK(static_cast<unsigned char>(bytes[ff + 2]) == 0x40);
    CHECK(static_cast<unsigned char>(bytes[ff + 3]) == 0x9C);
  }
  CHECK(errors->text.empty());
}

TEST_CASE("FldReader rejects damaged headers with a reason", "[io][fld]") {
  struct Case {
    std::string header, keyword;
  };
  const Case c = GENERATE(
      Case{"ndim=3\ndim1=5\ndim2=4\ndim3=3\nveclen=1\ndata=byte\n\f\f", "signature"},
      Case{"# AVS field file\nndim=2\ndim1=5\ndim2=4\ndim3=3\nveclen=1\ndata=byte\n\f\f", "ndim"},
      Case{"# AVS field file\nndim=3\ndim1=5\ndim3=3\nveclen=1\ndata=byte\n\f\f", "missing dim2"},
      Case{"# AVS field file\nndim=3\ndim1=5\ndim2=-4\ndim3=3\ndata=byte\n\f\f", "invalid dim2"},
      Case{"# AVS field file\nndim=3\ndim1=5\ndim2=4\ndim3=3\nveclen=3\ndata=byte\n\f\f", "veclen"},
      Case{"# AVS field file\nndim=3\ndim1=5\ndim2=4\ndim3=3\ndata=float\n\f\f", "float"},
      Case{"# AVS field file\nndim=3\ndim1=5\ndim2=4\ndim3=3\ndata=byte\n", "form feed"});
  TempDir dir;
  const std::string path = dir.file("bad.fld");
  writeText(path, c.header + std::string(200, '\x01'));

  vtkNew<voxlab::FldReader> reader;
  vtkNew<ErrorSink> errors;
  voxlab::test::readQuietly(reader.GetPointer(), errors.GetPointer(), path);
  INFO(c.header << "\n--\n" << errors->text);
  CHECK(reader->GetErrorCode() != vtkErrorCode::NoError);
  CHECK_THAT(errors->text, Catch::Contains(c.keyword));
  CHECK_THAT(errors->text, Catch::Contains(path));
  CHECK(reader->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE("FldReader reports truncated data and a missing file", "[io][fld]") {
  TempDir dir;
  vtkNew<voxlab::FldReader> reader;
  vtkNew<ErrorSink> errors;
  errors->watch(reader);

  const std::string path = dir.file("short.fld");
  writeText(path, kGoodHeader + std::string(50, '\x07')); // 120 bytes expected
  reader->SetFileName(path.c_str());
  reader->Update();
  CHECK(reader->GetErrorCode() == vtkErrorCode::PrematureEndOfFileError);
  CHECK_THAT(errors->text, Catch::Contains("truncated") && Catch::Contains("expected 120"));
  CHECK(reader->GetOutput()->GetNumberOfPoints() == 0);

  errors->text.clear();
  reader->SetFileName(dir.file("absent.fld").c_str());
  reader->Update();
  CHECK(reader->GetErrorCode() == vtkErrorCode::CannotOpenFileError);
  CHECK_THAT(errors->text, Catch::Contains("cannot open"));
  CHECK_FALSE(voxlab::FldReader::CanReadFile(dir.file("absent.fld")));
}

TEST_CASE("FldReader reuses a reader: a failed read leaves no stale volume", "[io][fld]") {
  TempDir dir;
  std::string error;
  REQUIRE(writeFld(makeVolume(VTK_UNSIGNED_CHAR), dir.file("good.fld"), error));
  writeText(dir.file("bad.fld"), "# AVS field file\nndim=4\n\f\f");
  vtkNew<voxlab::FldReader> reader;
  vtkNew<ErrorSink> errors;
  errors->watch(reader);
  reader->SetFileName(dir.file("good.fld").c_str());
  reader->Update();
  REQUIRE(reader->GetOutput()->GetNumberOfPoints() == 60);
  reader->SetFileName(dir.file("bad.fld").c_str());
  reader->Update();
  CHECK(reader->GetErrorCode() == vtkErrorCode::FileFormatError);
  CHECK(reader->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE("FldReader stops when a progress observer aborts", "[io][fld]") {
  TempDir dir;
  std::string error;
  REQUIRE(writeFld(makeVolume(VTK_UNSIGNED_SHORT), dir.file("v.fld"), error));
  vtkNew<voxlab::FldReader> reader;
  int calls = 0;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(&calls);
  abort->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    ++*static_cast<int*>(client);
    static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
  });
  reader->AddObserver(vtkCommand::ProgressEvent, abort);
  reader->SetFileName(dir.file("v.fld").c_str());
  reader->Update();
  CHECK(calls >= 1);
  CHECK(calls < 3); // stopped after the first slice rather than reading all three
  CHECK(reader->GetErrorCode() == vtkErrorCode::NoError);
  CHECK(reader->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE("writeFld refuses what the format cannot hold", "[io][fld]") {
  TempDir dir;
  std::string error;
  auto floats = vtkSmartPointer<vtkImageData>::New();
  floats->SetDimensions(2, 2, 2);
  floats->AllocateScalars(VTK_FLOAT, 1);
  CHECK_FALSE(writeFld(floats, dir.file("f.fld"), error));
  CHECK_THAT(error, Catch::Contains("float"));
  CHECK_FALSE(fs::exists(dir.file("f.fld")));

  auto rgb = vtkSmartPointer<vtkImageData>::New();
  rgb->SetDimensions(2, 2, 2);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  CHECK_FALSE(writeFld(rgb, dir.file("rgb.fld"), error));
  CHECK_THAT(error, Catch::Contains("3 components"));
  CHECK_FALSE(writeFld(nullptr, dir.file("n.fld"), error));
}

TEST_CASE("FldReader reads the course's headsq.fld", "[io][fld][data]") {
  const std::string path = std::string(VOXLAB_SHARED_DATA) + "/fld/headsq.fld";
  if (!fs::exists(path)) {
    VOXLAB_SKIP(path << " is absent");
  }
  vtkNew<voxlab::FldReader> reader;
  vtkNew<ErrorSink> errors;
  voxlab::test::readQuietly(reader.GetPointer(), errors.GetPointer(), path);
  INFO(errors->text);
  REQUIRE(reader->GetErrorCode() == vtkErrorCode::NoError);
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  CHECK(dims[0] == 64);
  CHECK(dims[1] == 64);
  CHECK(dims[2] == 93);
  CHECK(reader->GetOutput()->GetScalarType() == VTK_UNSIGNED_SHORT);
  double range[2];
  reader->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  // Values measured with Python from the file itself.
  CHECK(range[0] == 0.0);
  CHECK(range[1] == 3926.0);
  CHECK(reader->GetOutput()->GetScalarComponentAsDouble(32, 32, 40, 0) == 540.0);
}
