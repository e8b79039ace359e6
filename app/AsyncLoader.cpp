#include "AsyncLoader.h"

#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

namespace voxlab {

AsyncLoader::AsyncLoader(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<LoadResult>::finished, this, [this] {
    const LoadResult result = watcher_.result();
    emit finished(result);
  });
}

AsyncLoader::~AsyncLoader() {
  cancel();
  watcher_.waitForFinished();
}

void AsyncLoader::start(const QString& source, LoadOptions options) {
  cancel();
  watcher_.waitForFinished(); // the reader notices the flag at its next progress step
  source_ = source;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto flag = cancel_;
  // The destructor waits for the worker, so `this` outlives every call; events still queued when
  // it goes are dropped by Qt together with their receiver.
  options.progress = [flag, this](double fraction) {
    QMetaObject::invokeMethod(this, [this, fraction] { emit progress(fraction); },
                              Qt::QueuedConnection);
    return !flag->load();
  };
  const std::string path = source.toStdString();
  watcher_.setFuture(QtConcurrent::run([path, options] { return loadVolume(path, options); }));
}

void AsyncLoader::cancel() {
  if (cancel_) {
    cancel_->store(true);
  }
}

} // namespace voxlab
