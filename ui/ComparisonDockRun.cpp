// The comparison dock's long runs off the UI thread (issue 11): the work on a worker thread,
// this thread's event loop behind a progress dialog, progress handed over with a handshake so
// that a slot on the progress signal can cancel before the work goes on.
#include "ComparisonDock.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QProgressDialog>
#include <QTimer>

#include <thread>

namespace voxlab {

ComparisonDock::ModalRun::ModalRun(ComparisonDock& dock, const QString& label, const char* objectName,
                                   int showAfterMs, Qt::WindowModality modality)
    : dock_(dock), dialog_(std::make_unique<QProgressDialog>(label, tr("Cancel"), 0, 1000, &dock)) {
  dialog_->setObjectName(objectName);
  dialog_->setWindowModality(modality);
  dialog_->setMinimumDuration(showAfterMs);
  dialog_->setValue(0);
  QObject::connect(dialog_.get(), &QProgressDialog::canceled, dialog_.get(), [this] { cancelled_ = true; });
  dock_.cancelRequested_ = false;
  dock_.busy_ = true;
  dock_.debounce_->stop();
}

ComparisonDock::ModalRun::~ModalRun() { finish(); }

void ComparisonDock::ModalRun::run(const std::function<void()>& work) {
  QEventLoop loop;
  std::atomic<bool> done{false};
  std::thread worker([&] {
    work();
    done = true;
    QMetaObject::invokeMethod(&loop, &QEventLoop::quit, Qt::QueuedConnection);
  });
  if (!done) loop.exec();
  if (!done) cancelled_ = true; // the loop ended early (the application quits): stop the work
  {
    std::lock_guard<std::mutex> lock(mutex_);
    abandoned_ = true;
  }
  shown_.notify_all();
  worker.join();
}

bool ComparisonDock::ModalRun::report(double fraction, const QString& label) {
  if (cancelled_) return false;
  std::unique_lock<std::mutex> lock(mutex_);
  if (abandoned_) return !cancelled_;
  const std::uint64_t ticket = ++posted_;
  QMetaObject::invokeMethod(
      dialog_.get(), [this, fraction, label, ticket] { deliver(fraction, label, ticket); }, Qt::QueuedConnection);
  shown_.wait(lock, [&] { return acknowledged_ >= ticket || abandoned_; });
  return !cancelled_;
}

void ComparisonDock::ModalRun::deliver(double fraction, const QString& label, std::uint64_t ticket) {
  if (!label.isEmpty()) dialog_->setLabelText(label);
  if (dialog_->maximum() > dialog_->minimum()) dialog_->setValue(static_cast<int>(fraction * 1000));
  if (onProgress_) onProgress_(fraction);
  if (dialog_->wasCanceled() || dock_.cancelRequested_) cancelled_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    acknowledged_ = std::max(acknowledged_, ticket);
  }
  shown_.notify_all();
}

void ComparisonDock::ModalRun::finish() {
  if (finished_) return;
  finished_ = true;
  dock_.busy_ = false;
  dialog_->reset();
  dialog_->hide();
  if (dock_.changedWhileBusy_) {
    dock_.changedWhileBusy_ = false;
    dock_.scheduleUpdate();
  }
}

} // namespace voxlab
