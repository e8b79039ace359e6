#include <catch2/catch.hpp>

#include "../test_skip.h"

#include "io_test_helpers.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <zlib.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include "io/Inv3Reader.h"
#include "io/PropertyList.h"
#include "io/TarGzArchive.h"

namespace fs = std::filesystem;
using Catch::Contains;

namespace {

using voxlab::test::ErrorSink;

// One temporary folder per test, removed afterwards.
struct TempDir : voxlab::test::TempDir {
  TempDir() : voxlab::test::TempDir("voxlab_tar_") {}
};

// Hand-written tar so the tests need no tar binary and can produce every header variant.
struct Member {
  std::string name, data;
  char type = '0';
  enum Naming { Plain, UstarPrefix, GnuLongName, PaxPath } naming = Plain;
};

void putHeader(gzFile gz, const std::string& name, const std::string& prefix,
               std::size_t size, char type, bool gnu) {
  char h[512] = {};
  std::memcpy(h, name.data(), std::min<std::size_t>(name.size(), 100));
  std::memcpy(h + 100, "0000644", 7);
  std::memcpy(h + 108, "0001750", 7);
  std::memcpy(h + 116, "0001750", 7);
  std::snprintf(h + 124, 12, "%011llo", static_cast<unsigned long long>(size));
  std::memcpy(h + 136, "14017272330", 11);
  std::memset(h + 148, ' ', 8);
  h[156] = type;
  std::memcpy(h + 257, gnu ? "ustar  " : "ustar\0" "00", 8);
  std::memcpy(h + 345, prefix.data(), prefix.size());
  unsigned sum = 0;
  for (unsigned char c : h) sum += c;
  std::snprintf(h + 148, 7, "%06o", sum);
  gzwrite(gz, h, 512);
}

void putBody(gzFile gz, const std::string& data) {
  if (!data.empty()) gzwrite(gz, data.data(), static_cast<unsigned>(data.size()));
  const std::string pad((512 - data.size() % 512) % 512, '\0');
  if (!pad.empty()) gzwrite(gz, pad.data(), static_cast<unsigned>(pad.size()));
}

void writeTarGz(const std::string& path, const std::vector<Member>& members) {
  gzFile gz = gzopen(path.c_str(), "wb");
  REQUIRE(gz);
  for (const Member& m : members) {
    if (m.naming == Member::GnuLongName) {
      putHeader(gz, "././@LongLink", "", m.name.size() + 1, 'L', true);
      putBody(gz, m.name + '\0');
      putHeader(gz, m.name.substr(0, 100), "", m.data.size(), m.type, true);
    } else if (m.naming == Member::PaxPath) { // "<len> path=<name>\n", len counting itself
      const std::string rec = " path=" + m.name + "\n";
      std::string len = std::to_string(rec.size() + 2);
      len = std::to_string(rec.size() + len.size());
      putHeader(gz, "PaxHeaders/x", "", len.size() + rec.size(), 'x', false);
      putBody(gz, len + rec);
      putHeader(gz, "short-name", "", m.data.size(), m.type, false);
    } else if (m.naming == Member::UstarPrefix) {
      const std::size_t cut = m.name.rfind('/');
      putHeader(gz, m.name.substr(cut + 1), m.name.substr(0, cut), m.data.size(), m.type, false);
    } else {
      putHeader(gz, m.name, "", m.data.size(), m.type, false);
    }
    putBody(gz, m.data);
  }
  putBody(gz, std::string(1024, '\0'));
  gzclose(gz);
}

std::string noise(std::size_t n) { // incompressible, so truncating the .gz cuts into it
  std::string s(n, '\0');
  std::uint32_t x = 12345;
  for (char& c : s) c = static_cast<char>((x = x * 1664525u + 1013904223u) >> 24);
  return s;
}

std::string mainPlist(const std::string& dtype, const std::string& shape) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE plist PUBLIC "-//Apple Computer//DTD PLIST 1.0//EN"
 "http://www.apple.com/DTDs/PropertyList-1.0.dtd">
<plist version="1.0"><dict>
  <key>matrix</key><dict>
    <key>dtype</key><string>)" + dtype + R"(</string>
    <key>filename</key><string>matrix.dat</string>
    <key>shape</key><array>)" + shape + R"(</array>
  </dict>
  <key>modality</key><string>MR</string>
  <key>name</key><string>Test &amp; Patient</string>
  <key>spacing</key><array><real>0.5</real><real>0.75</real><integer>2</integer></array>
  <key>surfaces</key><dict>
    <key>0</key><string>surface_0.plist</string><key>10</key><string>surface_10.plist</string>
    <key>1</key><string>surface_1.plist</string><key>2</key><string>surface_2.plist</string>
  </dict>
  <key>visible</key><true/>
  <key>window_level</key><real>40.5</real>
  <key>window_width</key><real>400.0</real>
</dict></plist>
)";
}
const std::string kShape = "<integer>4</integer><integer>5</integer><integer>6</integer>";

template <typename T> std::string raw(const std::vector<T>& v) { // host is little-endian (x86)
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

std::vector<short> int16Samples() { // 6 x 5 x 4, negative and > 255 values
  std::vector<short> v(120);
  for (int i = 0; i < 120; ++i) v[i] = static_cast<short>(i * 37 - 2000);
  return v;
}

std::array<double, 3> dimsOf(vtkImageData* image) {
  int d[3];
  image->GetDimensions(d);
  return {double(d[0]), double(d[1]), double(d[2])};
}
std::array<double, 3> spacingOf(vtkImageData* image) {
  const double* s = image->GetSpacing();
  return {s[0], s[1], s[2]};
}
using Array3 = std::array<double, 3>;

} // namespace

TEST_CASE("TarGzArchive reads ustar, GNU and pax names and skips what is not wanted", "[io][tar]") {
  TempDir dir;
  const std::string longName = "proj/" + std::string(150, 'a') + "/deep.txt";
  const std::string prefixed = "proj/" + std::string(120, 'b') + "/pref.txt";
  const std::string paxName = "proj/" + std::string(200, 'c') + "/pax.txt";
  const std::string big = noise(1000);
  writeTarGz(dir.file("a.tar.gz"),
             {{"proj/", "", '5'}, {"proj/main.plist", "abc"}, {"proj/big.bin", big},
              {longName, "deep", '0', Member::GnuLongName},
              {prefixed, "prefix", '0', Member::UstarPrefix}, {"proj/link", "", '2'},
              {paxName, "pax!", '0', Member::PaxPath},
              {"proj/skipped.dat", std::string(700, 'x')}});
  voxlab::TarGzArchive tar;
  std::vector<double> fractions;
  REQUIRE(tar.read(
      dir.file("a.tar.gz"), [](const voxlab::TarEntry& e) { return e.name != "proj/skipped.dat"; },
      [&](double f) { return fractions.push_back(f), true; }));
  std::vector<std::string> names;
  for (const auto& e : tar.entries()) names.push_back(e.name);
  CHECK(names == std::vector<std::string>{"proj/main.plist", "proj/big.bin", longName, prefixed,
                                          paxName, "proj/skipped.dat"});
  CHECK(tar.entries()[1].size == 1000);
  CHECK(tar.entries()[5].size == 700);
  CHECK(tar.contents()[1] == std::vector<char>(big.begin(), big.end()));
  auto text = [&](const char* base) {
    const std::vector<char>* v = tar.find(base);
    return v ? std::string(v->begin(), v->end()) : std::string("<absent>");
  };
  CHECK(text("main.plist") == "abc");
  CHECK(text("proj/main.plist") == "abc");
  CHECK(text("deep.txt") == "deep");
  CHECK(text("pref.txt") == "prefix");
  CHECK(text("pax.txt") == "pax!");
  CHECK(tar.find("skipped.dat") == nullptr); // listed but not kept
  CHECK(tar.find("ain.plist") == nullptr);   // only whole path components match
  REQUIRE(!fractions.empty());
  CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  CHECK(fractions.back() <= 1.0);

  // A progress callback returning false stops the stream (here: after the first file).
  CHECK_FALSE(
      tar.read(dir.file("a.tar.gz"), nullptr, [&tar](double) { return tar.entries().empty(); }));
  CHECK(tar.cancelled());
  CHECK(tar.entries().size() == 1);
}

TEST_CASE("TarGzArchive rejects truncated, non-gzip and non-tar files", "[io][tar]") {
  TempDir dir;
  voxlab::TarGzArchive tar;
  auto keepAll = [](const voxlab::TarEntry&) { return true; };
  writeTarGz(dir.file("t.tar.gz"), {{"p/a.bin", noise(300000)}, {"p/b.bin", "b"}});
  fs::resize_file(dir.file("t.tar.gz"), fs::file_size(dir.file("t.tar.gz")) / 2);
  CHECK_FALSE(tar.read(dir.file("t.tar.gz"), keepAll));
  CHECK(tar.error() == "truncated archive");
  CHECK_FALSE(tar.cancelled());

  std::ofstream(dir.file("text.inv3")) << "this is not gzip data at all\n";
  CHECK_FALSE(tar.read(dir.file("text.inv3"), keepAll));
  CHECK_THAT(tar.error(), Contains("not a gzip"));

  gzFile gz = gzopen(dir.file("text.gz").c_str(), "wb");
  const std::string zs(2000, 'z');
  gzwrite(gz, zs.data(), static_cast<unsigned>(zs.size()));
  gzclose(gz);
  CHECK_FALSE(tar.read(dir.file("text.gz"), keepAll));
  CHECK_THAT(tar.error(), Contains("not a tar archive"));

  CHECK_FALSE(tar.read(dir.file("absent.tar.gz"), keepAll));
  CHECK_THAT(tar.error(), Contains("cannot open"));
}

TEST_CASE("parsePropertyList reads every plist type and reports bad XML", "[io][plist]") {
  using Kind = voxlab::PlistValue::Kind;
  voxlab::PlistValue root;
  std::string error;
  REQUIRE(voxlab::parsePropertyList(mainPlist("int16", kShape), root, error));
  CHECK(root.kind == Kind::Dict);
  CHECK(root.get("name")->text == "Test & Patient");
  CHECK((root.get("window_level")->kind == Kind::Real && root.get("window_level")->number == 40.5));
  CHECK((root.get("visible")->kind == Kind::Boolean && root.get("visible")->number == 1));
  const voxlab::PlistValue* shape = root.get("matrix")->get("shape");
  REQUIRE(shape->items.size() == 3);
  CHECK((shape->items[0].kind == Kind::Integer && shape->items[2].number == 6));
  CHECK(root.get("missing") == nullptr);
  CHECK(shape->get("x") == nullptr); // not a dict

  CHECK_FALSE(voxlab::parsePropertyList("<plist><dict><key>a</key></plist>", root, error));
  CHECK_THAT(error, Contains("mismatched tag"));
  CHECK_FALSE(voxlab::parsePropertyList("<plist><integer>1x</integer></plist>", root, error));
  CHECK_THAT(error, Contains("not a number"));
  CHECK_FALSE(voxlab::parsePropertyList("<html/>", root, error));
  CHECK_THAT(error, Contains("<plist>"));
}

TEST_CASE("Inv3Reader reads a generated project", "[io][inv3]") {
  TempDir dir;
  const std::string path = dir.file("test.inv3");
  const std::vector<short> samples = int16Samples();
  writeTarGz(path, {{"tmpxyz/", "", '5'}, {"tmpxyz/main.plist", mainPlist("int16", kShape)},
                    {"tmpxyz/mask_0.dat", noise(5000)}, {"tmpxyz/matrix.dat", raw(samples)},
                    {"tmpxyz/surface_0.plist", "<plist/>"}});
  CHECK(voxlab::Inv3Reader::CanReadFile(path));
  vtkNew<voxlab::Inv3Reader> reader;
  vtkNew<ErrorSink> errors;
  errors->watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  INFO(errors->text);
  REQUIRE(reader->GetErrorCode() == vtkErrorCode::NoError);
  CHECK(reader->GetModality() == "MR");
  CHECK(reader->GetPatientName() == "Test & Patient");
  CHECK(reader->HasWindow());
  CHECK(reader->GetWindowLevel() == 40.5);
  CHECK(reader->GetWindowWidth() == 400.0);
  using Names = std::vector<std::string>;
  CHECK(reader->GetSurfaceFiles() ==
        Names{"surface_0.plist", "surface_1.plist", "surface_2.plist", "surface_10.plist"});
  reader->Update();
  REQUIRE(reader->GetErrorCode() == vtkErrorCode::NoError);
  vtkImageData* out = reader->GetOutput();
  CHECK(dimsOf(out) == Array3{6, 5, 4});
  CHECK(spacingOf(out) == Array3{0.5, 0.75, 2.0});
  CHECK(out->GetOrigin()[0] == 0.0);
  CHECK(out->GetScalarType() == VTK_SHORT);
  int mismatches = 0;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 6; ++x)
        mismatches += out->GetScalarComponentAsDouble(x, y, z, 0) != samples[x + 6 * (y + 5 * z)];
  CHECK(mismatches == 0);
  CHECK(errors->text.empty());

  // Cancelling from a progress observer leaves an empty output and no error.
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
  });
  reader->AddObserver(vtkCommand::ProgressEvent, abort);
  reader->Modified();
  reader->Update();
  CHECK(reader->GetErrorCode() == vtkErrorCode::NoError);
  CHECK(reader->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE("Inv3Reader maps numpy dtypes", "[io][inv3]") {
  TempDir dir;
  const std::string path = dir.file("t.inv3");
  const int which = GENERATE(0, 1, 2);
  std::vector<float> f(120);
  std::vector<unsigned short> u16(120);
  std::vector<signed char> i8(120);
  for (int i = 0; i < 120; ++i) {
    f[i] = i * 0.25f - 3.0f;
    u16[i] = static_cast<unsigned short>(65535 - i * 300);
    i8[i] = static_cast<signed char>(i - 60);
  }
  const char* dtypes[] = {"float32", "uint16", "int8"};
  const std::string data[] = {raw(f), raw(u16), raw(i8)};
  const int types[] = {VTK_FLOAT, VTK_UNSIGNED_SHORT, VTK_SIGNED_CHAR};
  writeTarGz(path, {{"p/main.plist", mainPlist(dtypes[which], kShape)},
                    {"p/matrix.dat", data[which]}});
  vtkNew<voxlab::Inv3Reader> reader;
  vtkNew<ErrorSink> errors;
  voxlab::test::readQuietly(reader.GetPointer(), errors.GetPointer(), path);
  INFO(dtypes[which] << ": " << errors->text);
  REQUIRE(reader->GetErrorCode() == vtkErrorCode::NoError);
  CHECK(reader->GetOutput()->GetScalarType() == types[which]);
  const double expected[] = {f[67], double(u16[67]), double(i8[67])}; // voxel (1, 1, 2)
  CHECK(reader->GetOutput()->GetScalarComponentAsDouble(1, 1, 2, 0) == expected[which]);
}
TEST_CASE("Inv3Reader reports damaged projects", "[io][inv3]") {
  TempDir dir;
  const std::string path = dir.file("bad.inv3");
  vtkNew<voxlab::Inv3Reader> reader;
  vtkNew<ErrorSink> errors;
  errors->watch(reader);
  reader->SetFileName(path.c_str());
  auto expectFailure = [&](unsigned long code, const std::string& reason) {
    errors->text.clear();
    reader->Modified();
    reader->Update();
    INFO(errors->text);
    CHECK(reader->GetErrorCode() == code);
    CHECK_THAT(errors->text, Contains(reason) && Contains(path));
    CHECK(reader->GetOutput()->GetNumberOfPoints() == 0);
  };
  SECTION("matrix of the wrong size") {
    writeTarGz(path,
               {{"p/main.plist", mainPlist("int16", kShape)}, {"p/matrix.dat", "0123456789"}});
    expectFailure(vtkErrorCode::FileFormatError, "matrix.dat holds 10 bytes, expected 240");
  }
  SECTION("truncated after main.plist: information works, data fails") {
    writeTarGz(path, {{"p/main.plist", mainPlist("int16", kShape)}, {"p/pad.bin", noise(200000)},
                      {"p/matrix.dat", raw(int16Samples())}});
    fs::resize_file(path, fs::file_size(path) / 2);
    reader->UpdateInformation(); // stops after main.plist, never reaching the cut
    CHECK(reader->GetErrorCode() == vtkErrorCode::NoError);
    CHECK(reader->GetModality() == "MR");
    expectFailure(vtkErrorCode::PrematureEndOfFileError, "truncated archive");
  }
  SECTION("not gzip") {
    std::ofstream(path) << "<plist></plist>";
    expectFailure(vtkErrorCode::FileFormatError, "not a gzip");
    CHECK_FALSE(voxlab::Inv3Reader::CanReadFile(path));
  }
  SECTION("unsupported dtype") {
    writeTarGz(path, {{"p/main.plist", mainPlist("complex64", kShape)}});
    expectFailure(vtkErrorCode::FileFormatError, "dtype 'complex64'");
  }
  SECTION("bad shape") {
    writeTarGz(path, {{"p/main.plist", mainPlist("int16", "<integer>4</integer>")}});
    expectFailure(vtkErrorCode::FileFormatError, "shape");
  }
  SECTION("malformed main.plist") {
    writeTarGz(path, {{"p/main.plist", "<plist><dict></plist>"}});
    expectFailure(vtkErrorCode::FileFormatError, "main.plist: ");
  }
  SECTION("no main.plist") {
    writeTarGz(path, {{"p/matrix.dat", raw(int16Samples())}});
    expectFailure(vtkErrorCode::FileFormatError, "no main.plist");
  }
  SECTION("no matrix file") {
    writeTarGz(path, {{"p/main.plist", mainPlist("int16", kShape)}});
    expectFailure(vtkErrorCode::FileFormatError, "no matrix.dat");
  }
}

TEST_CASE("Inv3Reader reads InVesalius' Cranium example", "[io][inv3][data]") {
  const std::string path = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
  if (!fs::exists(path)) {
    VOXLAB_SKIP(path << " is absent");
  }
  vtkNew<voxlab::Inv3Reader> reader;
  vtkNew<ErrorSink> errors;
  voxlab::test::readQuietly(reader.GetPointer(), errors.GetPointer(), path);
  INFO(errors->text);
  REQUIRE(reader->GetErrorCode() == vtkErrorCode::NoError);
  CHECK(reader->GetModality() == "CT");
  CHECK(reader->GetPatientName() == "ProMED CT 0051");
  CHECK(reader->GetWindowLevel() == -18.0);
  CHECK(reader->GetWindowWidth() == 406.0);
  CHECK(reader->GetSurfaceFiles() ==
        std::vector<std::string>{"surface_0.plist", "surface_1.plist"});
  vtkImageData* out = reader->GetOutput();
  CHECK(dimsOf(out) == Array3{256, 256, 108});
  CHECK_THAT(out->GetSpacing()[0], Catch::WithinAbs(0.957031, 1e-4));
  CHECK_THAT(out->GetSpacing()[1], Catch::WithinAbs(0.957031, 1e-4));
  CHECK_THAT(out->GetSpacing()[2], Catch::WithinAbs(1.5, 1e-4));
  CHECK(out->GetScalarType() == VTK_SHORT);
  double range[2];
  out->GetPointData()->GetScalars()->GetRange(range);
  CHECK(range[0] == -1024.0);
  CHECK(range[1] == 2986.0); // measured with Python on the extracted matrix.dat
  CHECK(out->GetScalarComponentAsDouble(0, 0, 0, 0) == -998.0);
  CHECK(out->GetScalarComponentAsDouble(128, 128, 50, 0) == -6.0);
}
