#pragma once
// The central view: a header per side (mapper picker and last frame time) above one VtkViewport
// that shows the ComparisonScene. It knows mappers only through the MapperCatalog.
#include <QWidget>

#include <memory>

#include "vtk/ComparisonScene.h"

class QComboBox;
class QLabel;
class QImage;
class QTimer;

namespace voxlab {

class Document;
class VtkViewport;

enum class ScreenshotScope { WholeView, LeftSide, RightSide };

class ComparisonView : public QWidget {
  Q_OBJECT
public:
  explicit ComparisonView(Document* document, QWidget* parent = nullptr);
  ~ComparisonView() override;

  ComparisonScene& scene() { return *scene_; }
  VtkViewport* viewport() const { return viewport_; }

  void setMapper(Side side, const std::string& id);
  void setMode(Side side, core::RenderMode mode);
  void setLayout(ViewLayout layout);
  ViewLayout layout() const { return scene_->layout(); }

  void resetCamera();
  void orbit(double azimuthDeg, double elevationDeg);
  void zoom(double factor);
  void pan(double dxFraction, double dyFraction); // fractions of the view height
  void render();
  // Interactive (coarser) quality while a dock control is dragged, full quality after.
  void setInteracting(bool interacting);

  // What the window shows now, in device pixels; a side is cropped from the whole view. Waits
  // (running events) for our mapper's full frames, so a screenshot is never the coarse frame.
  QImage grab(ScreenshotScope scope);
  // Runs events (and renders) until every side of ours shows the current frame, full at rest
  // (coarse while a control is dragged); false after timeoutMs.
  bool waitForFullFrames(int timeoutMs);
  // The note over a side whose MinIP of the whole volume is empty (hidden otherwise), for the tests.
  QLabel* emptyHint(Side side) const { return emptyHint_[static_cast<int>(side)]; }

signals:
  void mapperChanged(voxlab::Side side, const QString& id);
  void frameTimesChanged(double leftMs, double rightMs);
  void layoutChanged(voxlab::ViewLayout layout);
  // The camera came to rest: a mouse interaction ended, or a step (keys, reset) moved it.
  void cameraMoved();

private:
  void applyDocument(); // mappers, properties and techniques of both sides from the document
  void onVolumeChanged();
  void updateTimes();
  QComboBox* makeMapperCombo(Side side);
  QComboBox* makeModeCombo(Side side);
  void updateModeHint(Side side);
  void updateThreadHint(Side side); // tooltips: does this side render on the UI thread?
  void updateEmptyHints(); // a MinIP side that can show nothing says why
  void placeEmptyHints();

protected:
  void resizeEvent(QResizeEvent* event) override;

private:

  Document* document_;
  VtkViewport* viewport_;
  std::unique_ptr<ComparisonScene> scene_;
  QComboBox* combo_[2];
  QComboBox* mode_[2];
  QLabel* time_[2];
  QWidget* rightHeader_;
  QLabel* emptyHint_[2];
  QTimer* emptyCheck_;
};

} // namespace voxlab
