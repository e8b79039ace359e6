#include "AsyncLoader.h"

#include <QMetaObject>

#include <atomic>
#include <mutex>
#include <thread>

namespace voxlab {

// Shared by the owner and its worker thread. The worker posts to `owner` only under the mutex
// and only while `owner` is set; the owner clears it (under the mutex) when it abandons the job
// or is destroyed, so a worker that outlives its owner never touches it.
struct AsyncLoader::Job {
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  AsyncLoader* owner = nullptr;
};

namespace {
std::mutex testFunctionMutex;
AsyncLoader::LoadFunction testFunction;

AsyncLoader::LoadFunction loadFunction() {
  std::lock_guard<std::mutex> lock(testFunctionMutex);
  if (testFunction) return testFunction;
  return [](const std::string& s, const LoadOptions& o) { return loadVolume(s, o); };
}
} // namespace

void AsyncLoader::setLoadFunctionForTesting(LoadFunction f) {
  std::lock_guard<std::mutex> lock(testFunctionMutex);
  testFunction = std::move(f);
}

AsyncLoader::AsyncLoader(QObject* parent) : QObject(parent) {}

AsyncLoader::~AsyncLoader() { abandon(); }

void AsyncLoader::abandon() {
  if (!job_) return;
  job_->cancel.store(true); // a reader that still reports progress stops at its next step
  {
    std::lock_guard<std::mutex> lock(job_->mutex);
    job_->owner = nullptr;
  }
  job_.reset();
}

void AsyncLoader::start(const QString& source, LoadOptions options) {
  abandon();
  ++generation_;
  source_ = source;
  auto job = std::make_shared<Job>();
  job->owner = this;
  job_ = job;
  options.progress = [job](double fraction) {
    std::lock_guard<std::mutex> lock(job->mutex);
    if (AsyncLoader* owner = job->owner) {
      QMetaObject::invokeMethod(
          owner, [owner, job, fraction] { if (owner->job_ == job) emit owner->progress(fraction); },
          Qt::QueuedConnection);
    }
    return !job->cancel.load();
  };
  const std::string path = source.toStdString();
  // A thread of its own, not a pool's: an abandoned load that never returns must not take a
  // slot the next load needs. Qt drops events queued for an owner that has gone.
  std::thread([job, path, options, load = loadFunction()] {
    const LoadResult result = load(path, options);
    std::lock_guard<std::mutex> lock(job->mutex);
    if (AsyncLoader* owner = job->owner) {
      QMetaObject::invokeMethod(owner, [owner, job, result] { owner->deliver(job, result); },
                                Qt::QueuedConnection);
    }
  }).detach();
}

void AsyncLoader::deliver(const std::shared_ptr<Job>& job, const LoadResult& result) {
  if (job != job_) return; // abandoned meanwhile
  job_.reset();
  emit finished(result);
}

void AsyncLoader::cancel() {
  if (!job_) return;
  abandon();
  const quint64 generation = ++generation_;
  LoadResult r;
  r.cancelled = true;
  r.error = "loading '" + source_.toStdString() + "' was cancelled";
  QMetaObject::invokeMethod(
      this, [this, generation, r] { if (generation_ == generation) emit finished(r); },
      Qt::QueuedConnection);
}

} // namespace voxlab
