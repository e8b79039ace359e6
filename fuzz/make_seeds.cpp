// Writes the seeds that our own writers make into the folder given: a session (sessionToJson of
// a default session with a camera and a plane, and an edited one), every built-in preset
// (presetToJson), and .fld volumes of both sample types (writeFld). Called by
// scripts/make-fuzz-corpus.sh, which adds the hand-written headers of the other formats.
#include "Session.h"
#include "TransferPreset.h"
#include "io/FldWriter.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>

#include <cstdio>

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

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: voxlab_fuzz_seeds CORPUS_ROOT\n");
    return 2;
  }
  const QString root = QString::fromLocal8Bit(argv[1]);
  for (const char* d : {"session", "preset", "fld_header"}) QDir().mkpath(root + "/" + d);
  bool ok = true;

  voxlab::Session plain;
  plain.source = "generated:marschner-lobb:64";
  ok &= writeBytes(root + "/session/default.json", QJsonDocument(voxlab::sessionToJson(plain)).toJson());
  voxlab::Session edited = plain;
  edited.camera.valid = true;
  edited.camera.parallel = true;
  edited.camera.parallelScale = 40;
  edited.sides[1].mapper = "fixedpoint";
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
  return ok ? 0 : 1;
}
