#pragma once
// The open document: the loaded volume and the one vtkVolumeProperty both sides render with.
// Docks and the view bind to its signals; it never touches a widget.
#include <QObject>

#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include "VolumeLoader.h"

namespace voxlab {

class Document : public QObject {
  Q_OBJECT
public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  bool hasVolume() const { return static_cast<bool>(volume_.image); }
  const LoadedVolume& volume() const { return volume_; }
  vtkVolumeProperty* property() const { return property_; }
  const std::string& presetId() const { return presetId_; }

  // Replaces the volume and applies the preset suited to it (or `presetId` when it names one).
  void setVolume(LoadedVolume volume, const std::string& presetId = {});
  // Returns false for an unknown id and changes nothing.
  bool applyPreset(const std::string& presetId);

signals:
  void volumeChanged();
  void propertyChanged();

private:
  LoadedVolume volume_;
  vtkSmartPointer<vtkVolumeProperty> property_;
  std::string presetId_;
};

} // namespace voxlab
