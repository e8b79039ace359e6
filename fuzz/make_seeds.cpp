// Writes the seeds that our own writers make into the folder given: a session (sessionToJson of
// a default session with a camera and a plane, and an edited one), every built-in preset
// (presetToJson), .fld volumes of both sample types (writeFld), and folder trees for the DICOM
// scan (FuzzTree.h) holding files vtk-dicom's vtkDICOMWriter made. Called by
// scripts/make-fuzz-corpus.sh, which adds the hand-written headers of the other formats.
#include "Session.h"
#include "TransferPreset.h"
#include "FuzzTree.h"
#include "io/FldWriter.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>

#include <vtkDICOMMRGenerator.h>
#include <vtkDICOMWriter.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

bool writeBytes(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

bool writeVolume(const std::string& path, int type, int nx, int ny, int nz) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(nx, ny, nz);
  image->AllocateScalars(type, 1);
  const vtkIdType n = image->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i) image->GetPointData()->GetScalars()->SetComponent(i, 0, double(i % 251));
  std::string error;
  if (!voxlab::writeFld(image, path, error)) {
    std::fprintf(stderr, "make_seeds: %s: %s\n", path.c_str(), error.c_str());
    return false;
  }
  return true;
}

std::vector<char> readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A DICOM series of `slices` 4 x 3 int16 slices written by vtk-dicom into `dir`; returns the
// files' contents in slice order.
std::vector<std::vector<char>> dicomSeries(const std::filesystem::path& dir, const char* pattern,
                                           const char* description, int slices) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 3, slices);
  image->SetSpacing(0.8, 0.8, 2.5);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* p = static_cast<short*>(image->GetScalarPointer());
  for (int i = 0; i < 4 * 3 * slices; ++i) p[i] = static_cast<short>(i * 7);
  vtkNew<vtkDICOMMRGenerator> generator;
  vtkNew<vtkDICOMWriter> writer;
  writer->SetGenerator(generator);
  writer->SetSeriesDescription(description);
  writer->SetFilePrefix(dir.string().c_str());
  writer->SetFilePattern(pattern);
  writer->SetInputData(image);
  writer->Write();
  std::vector<std::vector<char>> files;
  for (int i = 1; i <= slices; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, pattern + 3, i); // pattern is "%s/X%04.4d.dcm"
    files.push_back(readAll(dir / name));
  }
  return files;
}

bool writeTrees(const std::string& out) {
  namespace fs = std::filesystem;
  using voxlab::fuzz::TreeKind;
  const fs::path tmp = fs::temp_directory_path() / ("voxlab-seeds-" + std::to_string(getpid()));
  fs::create_directories(tmp);
  const auto a = dicomSeries(tmp, "%s/A%04.4d.dcm", "first", 3);
  const auto b = dicomSeries(tmp, "%s/B%04.4d.dcm", "second", 2);
  fs::remove_all(tmp);
  if (a.size() != 3 || b.size() != 2 || a[0].size() < 132) {
    std::fprintf(stderr, "make_seeds: vtkDICOMWriter wrote no files\n");
    return false;
  }
  auto save = [&](const char* name, const std::vector<std::uint8_t>& tree) {
    std::ofstream(out + "/" + name, std::ios::binary)
        .write(reinterpret_cast<const char*>(tree.data()), static_cast<std::streamsize>(tree.size()));
  };
  std::vector<std::uint8_t> one; // one slice in the root
  voxlab::fuzz::addFile(one, a[0]);
  save("one.tree", one);
  std::vector<std::uint8_t> series; // a series in a folder, with a text file beside it
  voxlab::fuzz::addKind(series, TreeKind::Folder);
  for (const auto& f : a) voxlab::fuzz::addFile(series, f);
  voxlab::fuzz::addKind(series, TreeKind::Up);
  voxlab::fuzz::addFile(series, std::vector<char>{'n', 'o', 't', 'e', '\n'});
  save("series.tree", series);
  // Two series, a link to a slice, a FIFO and a link to it, and a slice five folders down
  // (beyond the scan's depth limit).
  std::vector<std::uint8_t> mixed;
  for (const auto& f : a) voxlab::fuzz::addFile(mixed, f);
  voxlab::fuzz::addKind(mixed, TreeKind::Link);
  voxlab::fuzz::addKind(mixed, TreeKind::Folder);
  for (const auto& f : b) voxlab::fuzz::addFile(mixed, f);
  voxlab::fuzz::addKind(mixed, TreeKind::Fifo);
  voxlab::fuzz::addKind(mixed, TreeKind::Link);
  for (int i = 0; i < 5; ++i) voxlab::fuzz::addKind(mixed, TreeKind::Folder);
  voxlab::fuzz::addFile(mixed, b[0]);
  save("mixed.tree", mixed);
  return true;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: voxlab_fuzz_seeds CORPUS_ROOT\n");
    return 2;
  }
  const QString root = QString::fromLocal8Bit(argv[1]);
  for (const char* d : {"session", "preset", "fld_header", "dicom_scan"}) QDir().mkpath(root + "/" + d);
  bool ok = true;

  voxlab::Session plain;
  plain.source = "generated:marschner-lobb:64";
  ok &= writeBytes(root + "/session/default.json", QJsonDocument(voxlab::sessionToJson(plain)).toJson());
  voxlab::Session edited = plain;
  edited.camera.valid = true;
  edited.camera.parallel = true;
  edited.camera.parallelScale = 40;
  edited.sides[1].mapper = voxlab::mapper_id::kFixedPoint;
  edited.sides[0].mode = voxlab::core::RenderMode::Isosurface;
  edited.plane.enabled = true;
  edited.linked = true;
  ok &= writeBytes(root + "/session/edited.json", QJsonDocument(voxlab::sessionToJson(edited)).toJson());

  for (const voxlab::TransferPreset& p : voxlab::builtinPresets())
    ok &= writeBytes(root + "/preset/" + QString::fromStdString(p.id) + ".json",
                     QJsonDocument(voxlab::presetToJson(p)).toJson());

  const std::string fld = (root + "/fld_header/").toStdString();
  ok &= writeVolume(fld + "byte.fld", VTK_UNSIGNED_CHAR, 4, 3, 2);
  ok &= writeVolume(fld + "short.fld", VTK_UNSIGNED_SHORT, 3, 3, 3);
  ok &= writeTrees((root + "/dicom_scan").toStdString());
  return ok ? 0 : 1;
}
