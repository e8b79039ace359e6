#pragma once
// The comparison dock (issue 5): left against right, or either side against a converged
// reference render, as a difference heat map (|dRGB| or dE76), PSNR, SSIM on Lab, the largest
// error and the mean dE; a swipe and a flicker view of the two images; each side's median
// frame time over N frames after a warm-up; and a ray probe of our mapper. Both sides are
// rendered offscreen with the view's camera at one side's size (still quality, no labels), so
// the numbers do not depend on what the window last drew. Computation lives in
// app/SideComparison.h; this class only gathers the view's state and shows the results.
// "Error vs time…" runs the accuracy study (app/AccuracyStudy.h) on the current scene.
// The dock composes one panel per group, each its own class: DifferencePanel, FrameTimePanel,
// ReferencePanel, AccuracyStudyPanel and RayProbePanel; the dock runs what they ask for.
#include <QDockWidget>
#include <QImage>

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>

#include "AccuracyStudy.h"
#include "DifferencePanel.h"
#include "SceneSnapshot.h"
#include "SideComparison.h"

class QDialog;
class QProgressDialog;
class QTimer;

namespace voxlab {

class AccuracyStudyPanel;
class ComparisonImageWidget;
class ComparisonView;
class Document;
class FrameTimePanel;
class RayProbePanel;
class ReferencePanel;

class ComparisonDock : public QDockWidget {
  Q_OBJECT
public:
  static constexpr int kDebounceMs = 300; // after the view last rendered
  static constexpr int kShowProgressAfterMs = 400; // a quick comparison shows no dialog
  using Target = DifferencePanel::Target;

  ComparisonDock(ComparisonView* view, Document* document, QWidget* parent = nullptr);
  ~ComparisonDock() override;

  // Renders both sides and compares them as the target says; false (with the reason shown in
  // the dock and in lastError()) when there is nothing to compare.
  bool compare();
  // As compare(), timing N frames of each side after a warm-up frame.
  bool measure();
  // Renders the reference with a progress dialog; false when cancelled or failed (then the
  // previous reference, if any, stays).
  bool renderReferenceNow();
  void cancelReference() { cancelRequested_ = true; }
  // The accuracy study of the current scene (the view's camera, the left side's transfer
  // function and mode, kStudySize pixels, the quick variant set unless "full" is checked), with
  // a progress dialog; then shows the error-vs-time plot. False when cancelled or failed (then
  // the previous plot, if any, stays).
  static constexpr int kStudySize = 192;
  bool runAccuracyStudy();
  void cancelAccuracyStudy() { cancelRequested_ = true; }
  const std::vector<AccuracyPoint>& accuracyPoints() const { return accuracyPoints_; }
  const QImage& accuracyPlot() const { return accuracyPlot_; }
  QDialog* accuracyPlotDialog() const;
  bool saveAccuracyCsv(const QString& path);

  void setTarget(Target target);
  Target target() const;
  bool hasResult() const { return result_.ok; }
  const core::ImageComparison& metrics() const { return result_.metrics; }
  const DifferenceResult& result() const { return result_; }
  bool hasReference() const { return !reference_.pixels.empty(); }
  const RgbImage& referenceImage() const { return reference_; }
  const SidesResult& sides() const { return sides_; }
  const QString& lastError() const { return lastError_; }
  // A comparison, measurement, reference or study is running (on its worker thread).
  bool isBusy() const { return busy_; }
  ComparisonImageWidget* imageWidget() const { return difference_->image(); }
  RayProbePanel* probePanel() const { return probe_; }

signals:
  void compared(bool ok);
  void referenceProgress(double fraction);
  void accuracyProgress(double fraction);

private:
  bool sideSize(int& width, int& height);
  SidesRequest sidesRequest(int width, int height, int frames) const;
  // The request on copies of the scene (kept in `keep`) that a worker may read.
  SidesRequest detached(SidesRequest request, SceneSnapshot& keep) const;
  bool render(int frames);
  bool updateDifference(); // from the last images, no rendering
  void showTiming();
  void fail(const QString& why);
  void scheduleUpdate();
  QString sideName(Side side) const;
  std::string referenceKey(Side side, int width, int height) const;

  ComparisonView* view_;
  Document* document_;
  DifferencePanel* difference_;
  FrameTimePanel* frameTime_;
  ReferencePanel* referencePanel_;
  AccuracyStudyPanel* accuracy_;
  RayProbePanel* probe_;
  QTimer* debounce_;

  SidesResult sides_;
  DifferenceResult result_;
  RgbImage reference_;
  Side referenceSide_ = Side::Left;
  std::string referenceKey_;
  QString referenceLabel_;
  QString lastError_;
  std::vector<AccuracyPoint> accuracyPoints_;
  QImage accuracyPlot_;
  QString accuracyLabel_;
  bool busy_ = false;
  bool changedWhileBusy_ = false; // the view rendered during a run: compare again after it
  std::atomic<bool> cancelRequested_{false};

  // A long computation (both sides' renders, the reference, the accuracy study) on a worker
  // thread while this (the UI) thread runs its event loop behind a progress dialog (issue 11):
  // auto-compare held, Cancel and cancel*() honoured. The work reads only copies of the scene
  // (SceneSnapshot) and renders in offscreen windows of its own, so the view goes on rendering
  // meanwhile. finish() (or the destructor) restores the dock.
  class ModalRun {
  public:
    ModalRun(ComparisonDock& dock, const QString& label, const char* objectName, int showAfterMs = 0,
             Qt::WindowModality modality = Qt::WindowModal);
    ~ModalRun();
    ModalRun(const ModalRun&) = delete;
    ModalRun& operator=(const ModalRun&) = delete;
    // Runs `work` on a worker thread; returns once it has returned, events running meanwhile.
    void run(const std::function<void()>& work);
    // From the work, on any thread: the fraction done (and a new label); waits until the UI
    // thread has shown it (its signals may cancel the run), then false once cancelled.
    bool report(double fraction, const QString& label = {});
    void onProgress(std::function<void(double)> f) { onProgress_ = std::move(f); } // on the UI thread
    bool cancelled() const { return cancelled_; }
    QProgressDialog& dialog() { return *dialog_; }
    void finish();

  private:
    void deliver(double fraction, const QString& label, std::uint64_t ticket);

    ComparisonDock& dock_;
    std::unique_ptr<QProgressDialog> dialog_;
    std::function<void(double)> onProgress_;
    std::atomic<bool> cancelled_{false};
    std::mutex mutex_;
    std::condition_variable shown_;
    std::uint64_t posted_ = 0, acknowledged_ = 0;
    bool abandoned_ = false; // the UI thread waits no more: report() returns at once
    bool finished_ = false;
  };
};

} // namespace voxlab
