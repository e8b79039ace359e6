// The autosave (issue 10, item 8) without a window: a burst of changes writes once, the file
// loads back as the session, and the marker tells a crash from a clean exit.
#include "Autosave.h"
#include "Session.h"
#include "../ui/ui_test_helpers.h" // the one application object of this executable

#include <catch2/catch.hpp>

#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace voxlab;

namespace {
constexpr int kDelayMs = 200;
constexpr int kWaitMs = 20000; // a limit for a stalled machine, never a pass condition
} // namespace

TEST_CASE("autosave: a burst of changes writes once, and the file loads back as the session", "[autosave]") {
  testing::app();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  Autosave autosave(dir.path());
  autosave.setDelay(kDelayMs);
  REQUIRE(autosave.start());

  Session s;
  s.source = "generated:sphere:16";
  s.presetId = "ct-bone";
  s.side(0).mode = core::RenderMode::Isosurface;
  s.side(1).mode = core::RenderMode::Mip;
  s.sideBySide = false;
  s.plane.enabled = true;
  s.transfer[0] = s.transfer[1] = TransferFunction(0.0, 1.0); // a ramp: sessions need points
  autosave.setSessionSource([&s]() -> std::optional<Session> { return s; });

  QSignalSpy saved(&autosave, &Autosave::saved);
  for (int i = 0; i < 50; ++i) { // 50 edits of one drag, faster than the delay
    s.plane.offset = i;
    autosave.changed();
  }
  CHECK(autosave.writes() == 0); // nothing before the delay has passed
  REQUIRE(saved.wait(kWaitMs));
  QTest::qWait(3 * kDelayMs); // nothing changed since: no second write may follow
  CHECK(saved.count() == 1);
  CHECK(autosave.writes() == 1);
  CHECK(saved.at(0).at(0).toString() == autosave.filePath());

  Session back;
  QString error;
  const bool read = loadSession(autosave.filePath(), back, error);
  INFO(error.toStdString());
  REQUIRE(read);
  CHECK(back.source == "generated:sphere:16");
  CHECK(back.presetId == "ct-bone");
  CHECK(back.side(0).mode == core::RenderMode::Isosurface);
  CHECK(back.side(1).mode == core::RenderMode::Mip);
  CHECK_FALSE(back.sideBySide);
  CHECK(back.plane.enabled);
  CHECK(back.plane.offset == 49.0); // the last edit of the burst

  // A later burst writes again, with what changed.
  s.presetId = "mri";
  for (int i = 0; i < 10; ++i) autosave.changed();
  REQUIRE(saved.wait(kWaitMs));
  CHECK(autosave.writes() == 2);
  REQUIRE(loadSession(autosave.filePath(), back, error));
  CHECK(back.presetId == "mri");
}

TEST_CASE("autosave: nothing is written before start, or while no session exists", "[autosave]") {
  testing::app();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  Autosave autosave(dir.path());
  autosave.setDelay(kDelayMs);
  bool haveSession = false;
  autosave.setSessionSource([&]() -> std::optional<Session> {
    if (!haveSession) return std::nullopt;
    Session s;
    s.source = "generated:ramp:8";
    return s;
  });
  autosave.changed(); // not started: ignored
  CHECK(autosave.flush());
  REQUIRE(autosave.start());
  autosave.changed();
  CHECK(autosave.flush()); // started, but no volume open: nothing to write
  CHECK(autosave.writes() == 0);
  CHECK_FALSE(QFileInfo::exists(autosave.filePath()));
  haveSession = true;
  autosave.changed();
  CHECK(autosave.flush()); // a pending change is written at once
  CHECK(autosave.writes() == 1);
  CHECK(QFileInfo(autosave.filePath()).isFile());
}

TEST_CASE("autosave: a living viewer's marker is no crash, and a clean finish leaves nothing to restore", "[autosave]") {
  testing::app();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  auto first = std::make_unique<Autosave>(dir.path());
  CHECK_FALSE(first->needsRestore()); // nothing there yet
  REQUIRE(first->start());
  first->setSessionSource([]() -> std::optional<Session> {
    Session s;
    s.source = "generated:ramp:8";
    return s;
  });
  first->changed();
  REQUIRE(first->flush());
  REQUIRE(QFileInfo(first->filePath()).isFile());
  REQUIRE(QFileInfo::exists(first->markerPath()));

  // A second viewer beside the first: the marker belongs to a living process (this one).
  Autosave second(dir.path());
  CHECK_FALSE(second.needsRestore());
  CHECK_FALSE(second.start());
  CHECK_FALSE(second.running());

  first->finish();
  CHECK_FALSE(QFileInfo::exists(first->markerPath()));
  CHECK_FALSE(QFileInfo::exists(first->filePath()));
  CHECK_FALSE(Autosave(dir.path()).needsRestore());
  CHECK(second.start()); // free now
}
