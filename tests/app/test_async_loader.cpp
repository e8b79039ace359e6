// AsyncLoader never waits for a worker: a load that does not return is abandoned, Cancel
// reports at once, the next file opens, and the abandoned load's late result is dropped.
// The worker's load function is replaced by one that blocks until the test releases it, so the
// order of events is fixed without any timing.
#include "AsyncLoader.h"

#include <catch2/catch.hpp>

#include <QCoreApplication>

#include <condition_variable>
#include <mutex>
#include <vector>

using namespace voxlab;

namespace {
QCoreApplication& app() {
  static int argc = 1;
  static char name[] = "voxlab_app_tests";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* instance =
      QCoreApplication::instance() ? nullptr : new QCoreApplication(argc, argv);
  return instance ? *instance : *QCoreApplication::instance();
}

// Loads of "hang:*" block until release(); every other source loads a tiny generated volume.
struct Gate {
  std::mutex m;
  std::condition_variable cv;
  bool open = false;
  int waiting = 0;
  void release() {
    std::lock_guard<std::mutex> l(m);
    open = true;
    cv.notify_all();
  }
  void waitUntilBlocked(int n) {
    std::unique_lock<std::mutex> l(m);
    cv.wait(l, [&] { return waiting >= n; });
  }
};

// Runs the event loop until `done` holds; events are processed, nothing is timed.
template <typename F> void processUntil(F done) {
  while (!done()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
}
} // namespace

TEST_CASE("a load that never returns is abandoned: cancel reports at once and the next file opens",
          "[app][async]") {
  app();
  auto gate = std::make_shared<Gate>();
  AsyncLoader::setLoadFunctionForTesting([gate](const std::string& source, const LoadOptions& o) {
    if (source.rfind("hang:", 0) == 0) {
      std::unique_lock<std::mutex> l(gate->m);
      ++gate->waiting;
      gate->cv.notify_all();
      gate->cv.wait(l, [&] { return gate->open; });
      LoadResult late;
      late.ok = true;
      late.volume.source = source; // would show as a loaded volume if it were delivered
      return late;
    }
    return loadVolume(source, o);
  });
  std::vector<LoadResult> results;
  {
    AsyncLoader loader;
    QObject::connect(&loader, &AsyncLoader::finished, [&](const LoadResult& r) { results.push_back(r); });

    loader.start("hang:first");
    gate->waitUntilBlocked(1);
    CHECK(loader.busy());
    loader.cancel(); // returns at once although the worker is stuck
    CHECK_FALSE(loader.busy());
    processUntil([&] { return !results.empty(); });
    REQUIRE(results.size() == 1);
    CHECK(results[0].cancelled);
    CHECK(results[0].error == "loading 'hang:first' was cancelled");

    // Starting while a load hangs does not wait for it either.
    loader.start("hang:second");
    gate->waitUntilBlocked(2);
    loader.start("generated:ramp:8");
    processUntil([&] { return results.size() == 2; });
    CHECK(results[1].ok);
    CHECK(results[1].volume.info.dims[0] == 8);
    CHECK(loader.source() == "generated:ramp:8");

    // A cancel right before a new start is not reported after the new load began.
    loader.start("hang:third");
    gate->waitUntilBlocked(3);
    loader.cancel();
    loader.start("generated:ramp:4");
    processUntil([&] { return results.size() == 3; });
    CHECK(results[2].ok);
    CHECK(results[2].volume.info.dims[0] == 4);

    // The stuck loads finish now: their results are dropped, nothing more is reported.
    gate->release();
    loader.start("generated:ramp:2");
    processUntil([&] { return results.size() == 4; });
    CHECK(results[3].volume.info.dims[0] == 2);
    QCoreApplication::processEvents();
  }
  CHECK(results.size() == 4);
  AsyncLoader::setLoadFunctionForTesting({});
}

TEST_CASE("an AsyncLoader destroyed while its worker hangs does not wait for it", "[app][async]") {
  app();
  auto gate = std::make_shared<Gate>();
  AsyncLoader::setLoadFunctionForTesting([gate](const std::string&, const LoadOptions&) {
    std::unique_lock<std::mutex> l(gate->m);
    ++gate->waiting;
    gate->cv.notify_all();
    gate->cv.wait(l, [&] { return gate->open; });
    return LoadResult{};
  });
  bool reported = false;
  {
    AsyncLoader loader;
    QObject::connect(&loader, &AsyncLoader::finished, [&](const LoadResult&) { reported = true; });
    loader.start("anything");
    gate->waitUntilBlocked(1);
  } // the destructor returns with the worker still blocked
  gate->release(); // the worker finishes after its owner is gone and must not touch it
  AsyncLoader::setLoadFunctionForTesting({});
  AsyncLoader other; // the event loop still works; nothing was delivered to the dead loader
  QObject::connect(&other, &AsyncLoader::finished, [&](const LoadResult&) { reported = true; });
  other.start("generated:ramp:2");
  processUntil([&] { return reported; });
  CHECK(reported);
}
