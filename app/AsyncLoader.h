#pragma once
// Runs loadVolume() on a worker thread, reports progress on the owner's thread and can be
// cancelled. Nothing here ever waits for a worker: a load that does not finish (a reader stuck
// in a damaged file) is abandoned, Cancel reports `finished(cancelled)` at once, and the next
// start() runs beside the abandoned one, whose result is dropped when it comes.
#include <QObject>
#include <QString>

#include <functional>
#include <memory>

#include "VolumeLoader.h"

namespace voxlab {

class AsyncLoader : public QObject {
  Q_OBJECT
public:
  using LoadFunction = std::function<LoadResult(const std::string&, const LoadOptions&)>;

  explicit AsyncLoader(QObject* parent = nullptr);
  ~AsyncLoader() override;

  // Abandons the load in flight (if any) and starts this one.
  void start(const QString& source, LoadOptions options = {});
  // Abandons the load in flight; `finished` with cancelled = true follows from the event loop.
  void cancel();
  bool busy() const { return job_ != nullptr; }
  const QString& source() const { return source_; }

  // For tests: what the worker runs instead of loadVolume (empty: loadVolume).
  static void setLoadFunctionForTesting(LoadFunction f);

signals:
  void progress(double fraction); // 0..1
  void finished(const voxlab::LoadResult& result);

private:
  struct Job;
  void abandon();
  void deliver(const std::shared_ptr<Job>& job, const LoadResult& result);

  std::shared_ptr<Job> job_; // the load whose result will be reported; null when idle
  quint64 generation_ = 0;   // bumped by start() and cancel(): a stale cancellation is dropped
  QString source_;
};

} // namespace voxlab
