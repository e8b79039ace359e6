#pragma once
// A session: everything needed to reproduce an image — the data source, the camera, both sides'
// render settings, the front and back transfer functions, the cutting plane and the crop box — as JSON.
// Written atomically (QSaveFile); reading a broken file reports why and changes nothing.
#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <array>
#include <string>

#include "SideSettings.h"
#include "Slab.h"
#include "TransferFunction.h"

namespace voxlab {

struct CameraState {
  bool valid = false; // false: reset the camera as for a freshly loaded volume
  double position[3] = {0, 0, 1};
  double focalPoint[3] = {0, 0, 0};
  double viewUp[3] = {0, 1, 0};
  double viewAngle = 30.0;
  bool parallel = false;
  double parallelScale = 1.0;
};

struct Session {
  std::string source;   // file, folder or generated:FIELD:N
  std::string modality; // hint for generated and headerless data
  int dicomSeries = 0;
  std::string presetId; // the preset the transfer function started from (informative)
  CameraState camera;
  bool sideBySide = true;
  bool linked = false; // render settings edits apply to both sides
  std::array<SideSettings, 2> sides;              // left, right
  std::array<TransferFunction, 2> transfer;       // TransferChoice::Front, ::Back
  CutPlaneSettings plane;
  SlabSettings slab; // around the plane; absent in older sessions: off
  CropBox crop; // absent in older sessions: off

  SideSettings& side(int i) { return sides[static_cast<std::size_t>(i)]; }
  TransferFunction& tf(TransferChoice c) { return transfer[static_cast<std::size_t>(c)]; }
  const TransferFunction& tf(TransferChoice c) const { return transfer[static_cast<std::size_t>(c)]; }
};

constexpr int kSessionFormatVersion = 1;

QJsonObject sessionToJson(const Session& session);
// Parses a session; on error `out` is unchanged and `error` names the bad member.
bool sessionFromJson(const QByteArray& json, Session& out, QString& error);

// A relative source is resolved against the session file's folder when read.
bool saveSession(const QString& path, const Session& session, QString& error);
bool loadSession(const QString& path, Session& out, QString& error);

} // namespace voxlab
