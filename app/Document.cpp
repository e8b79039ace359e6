#include "Document.h"

#include "TransferPreset.h"

#include <vtkImageData.h>
#include <vtkVolumeProperty.h>

namespace voxlab {

Document::Document(QObject* parent)
    : QObject(parent), property_(vtkSmartPointer<vtkVolumeProperty>::New()) {}

Document::~Document() = default;

void Document::setVolume(LoadedVolume volume, const std::string& presetId) {
  volume_ = std::move(volume);
  const TransferPreset* p = presetId.empty() ? nullptr : findPreset(presetId);
  if (!p) {
    p = &defaultPresetFor(volume_.info.modality, volume_.info.range[0]);
  }
  presetId_ = p->id;
  voxlab::applyPreset(*p, volume_.info.range[0], volume_.info.range[1], property_);
  emit volumeChanged();
  emit propertyChanged();
}

bool Document::applyPreset(const std::string& presetId) {
  const TransferPreset* p = findPreset(presetId);
  if (!p) {
    return false;
  }
  presetId_ = p->id;
  voxlab::applyPreset(*p, volume_.info.range[0], volume_.info.range[1], property_);
  emit propertyChanged();
  return true;
}

} // namespace voxlab
