#include "Document.h"

#include "MinIpCoverage.h"
#include "TransferPreset.h"
#include "vtk/MapperCatalog.h"

#include <vtkImageData.h>
#include <vtkVolumeProperty.h>

#include <algorithm>

namespace voxlab {

Document::Document(QObject* parent) : QObject(parent) {
  session_.transfer = {TransferFunction(0.0, 1.0), TransferFunction(0.0, 1.0)};
  session_.side(1).mapper = defaultMapper(1).id; // ours against VTK's CPU reference by default
  rebuild();
}

Document::~Document() = default;

void Document::rebuild() {
  VolumeInfo info = volume_.info;
  if (!hasVolume()) {
    info.range[0] = 0.0;
    info.range[1] = 1.0;
  }
  buildScene(session_, info, setup_);
}

void Document::adaptToModes(const Session& before, Session& next) {
  if (!hasVolume()) return;
  firstSight_.adapt(before, next, volume_.info, [this]() -> const GradientHistogram& { return gradientHistogram(); });
}

void Document::setSession(const Session& session, bool asGiven) {
  Session next = session;
  if (asGiven) {
    firstSight_.sessionApplied();
  } else {
    adaptToModes(session_, next);
  }
  session_ = next;
  rebuild();
  emit propertyChanged();
}

void Document::setSide(int side, const SideSettings& settings) {
  Session next = session_;
  next.side(side) = settings;
  adaptToModes(session_, next);
  session_ = next;
  rebuild();
  emit propertyChanged();
}

void Document::setTransfer(TransferChoice which, const TransferFunction& tf) {
  session_.tf(which) = tf;
  rebuild();
  emit propertyChanged();
}

void Document::setPlane(const CutPlaneSettings& plane) {
  session_.plane = plane;
  rebuild();
  emit propertyChanged();
}

void Document::setVolume(LoadedVolume volume, const std::string& presetId) {
  volume_ = std::move(volume);
  gradientHistogram_.reset();
  faceHistogram_.reset();
  std::optional<TransferPreset> p = presetId.empty() ? std::nullopt : lookupPreset(presetId);
  if (!p) p = defaultPresetFor(volume_.info.modality, volume_.info.range[0]);
  TransferPreset look = *p;
  if (presetId.empty()) look.mode.reset(); // the data's default keeps the modes the user picked
  applyPresetToSession(look, volume_.info, session_);
  session_.source = volume_.source;
  session_.modality = volume_.info.modality;
  session_.plane.offset = 0.0;
  for (SideSettings& side : session_.sides) { // iso values and triangles were the old data's values
    side.front = SideLook{};
    side.back = SideLook{};
  }
  // The data's default look fits the modes the sides keep; a named preset applies as given.
  firstSight_.presetApplied(session_, presetId.empty() ? std::nullopt : look.mode);
  if (presetId.empty()) {
    firstSight_.adaptLoaded(session_, volume_.info, [this]() -> const GradientHistogram& { return gradientHistogram(); });
  }
  fitCrop(session_);
  rebuild();
  emit volumeChanged();
  emit propertyChanged();
}

bool Document::applyPreset(const std::string& presetId) {
  const std::optional<TransferPreset> p = lookupPreset(presetId);
  return p && applyPreset(*p);
}

bool Document::applyPreset(const TransferPreset& preset) {
  VolumeInfo info = volume_.info;
  if (!hasVolume()) {
    info.range[0] = 0.0;
    info.range[1] = 1.0;
  }
  applyPresetToSession(preset, info, session_);
  firstSight_.presetApplied(session_, preset.mode);
  rebuild();
  emit propertyChanged();
  return true;
}

void Document::volumeBounds(double bounds[6]) const {
  std::fill(bounds, bounds + 6, 0.0);
  if (hasVolume()) volume_.image->GetBounds(bounds);
}

bool Document::fitCrop(Session& session) {
  cropWasReset_ = false;
  if (!hasVolume()) return false;
  double b[6];
  volumeBounds(b);
  if (session.crop.fits(b)) return false;
  session.crop.reset(b);
  cropWasReset_ = session.crop.enabled;
  return cropWasReset_;
}

const core::Histogram& Document::faceHistogram() {
  if (!faceHistogram_) {
    faceHistogram_ = std::make_unique<core::Histogram>(voxlab::faceHistogram(volume_.image, valueMin(), valueMax()));
  }
  return *faceHistogram_;
}

const GradientHistogram& Document::gradientHistogram() {
  if (!gradientHistogram_) {
    gradientHistogram_ = std::make_unique<GradientHistogram>(computeGradientHistogram(volume_.image));
  }
  return *gradientHistogram_;
}

} // namespace voxlab
