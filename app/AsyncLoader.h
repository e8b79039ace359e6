#pragma once
// Runs loadVolume() on a worker thread, reports progress on the owner's thread and can be
// cancelled. Starting a new load cancels the one in flight.
#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

#include "VolumeLoader.h"

namespace voxlab {

class AsyncLoader : public QObject {
  Q_OBJECT
public:
  explicit AsyncLoader(QObject* parent = nullptr);
  ~AsyncLoader() override;

  void start(const QString& source, LoadOptions options = {});
  void cancel();
  bool busy() const { return watcher_.isRunning(); }
  const QString& source() const { return source_; }

signals:
  void progress(double fraction); // 0..1
  void finished(const voxlab::LoadResult& result);

private:
  QFutureWatcher<LoadResult> watcher_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  QString source_;
};

} // namespace voxlab
