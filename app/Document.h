#pragma once
// The open document: the loaded volume and the session settings both sides render with (front
// and back transfer functions, each side's render settings, the cutting plane), turned into
// vtkVolumeProperty objects and Techniques that the view shows. Docks and the view bind to
// its signals; it never touches a widget.
#include <QObject>

#include <memory>

#include "FirstSightLooks.h"
#include "GradientHistogram.h"
#include "SceneSetup.h"
#include "Session.h"
#include "VolumeLoader.h"

class vtkVolumeProperty;

namespace voxlab {

class Document : public QObject {
  Q_OBJECT
public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  bool hasVolume() const { return static_cast<bool>(volume_.image); }
  const LoadedVolume& volume() const { return volume_; }
  // The left side's property in front of the plane (the whole volume when it is off).
  vtkVolumeProperty* property() const { return setup_.property[0]; }
  vtkVolumeProperty* property(int side) const { return setup_.property[side]; }
  const Technique& technique(int side) const { return setup_.technique[side]; }
  const std::string& presetId() const { return session_.presetId; }
  double valueMin() const { return hasVolume() ? volume_.info.range[0] : 0.0; }
  double valueMax() const { return hasVolume() ? volume_.info.range[1] : 1.0; }

  // The settings being edited. Camera and source are filled in by whoever saves.
  const Session& session() const { return session_; }
  // `asGiven` (a saved session opened): no first-sight default replaces anything in it.
  void setSession(const Session& session, bool asGiven = false);
  void setSide(int side, const SideSettings& settings);
  void setTransfer(TransferChoice which, const TransferFunction& tf);
  void setPlane(const CutPlaneSettings& plane);

  // Replaces the volume; the preset suited to it (or `presetId` when it names one) sets the
  // transfer functions and shading, the sides keep their mappers and modes.
  void setVolume(LoadedVolume volume, const std::string& presetId = {});
  // Built-in or user preset, technique included; false for an unknown id, changing nothing.
  bool applyPreset(const std::string& presetId);
  bool applyPreset(const TransferPreset& preset);

  // The crop box (Session::crop) against the open volume: `session`'s box is reset to the
  // volume's bounds unless it fits them; true (and cropWasReset() true until the next call) when
  // a box that was on had to be reset. A new volume keeps the box only when it fits.
  bool fitCrop(Session& session);
  bool cropWasReset() const { return cropWasReset_; }
  void volumeBounds(double bounds[6]) const; // world coordinates; zeros without a volume

  // Value x gradient-magnitude histogram of the volume, computed on first use.
  const GradientHistogram& gradientHistogram();
  // Values on the volume's faces (MinIpCoverage.h), computed on first use.
  const core::Histogram& faceHistogram();

signals:
  void volumeChanged();
  void propertyChanged(); // any session setting changed; the view re-renders

private:
  void rebuild();
  // The first-sight defaults for the modes `next` switches on (FirstSightLooks).
  void adaptToModes(const Session& before, Session& next);

  LoadedVolume volume_;
  Session session_;
  SceneSetup setup_;
  std::unique_ptr<GradientHistogram> gradientHistogram_;
  FirstSightLooks firstSight_;
  std::unique_ptr<core::Histogram> faceHistogram_;
  bool cropWasReset_ = false;
};

} // namespace voxlab
