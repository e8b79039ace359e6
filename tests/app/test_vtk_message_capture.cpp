// VtkMessageCapture: what VTK prints through vtkOutputWindow on the capturing thread is kept
// (errors, and warnings that say data is missing), other threads' output is left alone.
#include "VtkMessageCapture.h"

#include <catch2/catch.hpp>

#include <vtkObject.h>
#include <vtkOutputWindow.h>
#include <vtkSetGet.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <thread>
#include <unistd.h>

using namespace voxlab;
using Catch::Matchers::Contains;

TEST_CASE("VTK's errors and truncation warnings on this thread are captured", "[app][vtk-capture]") {
  {
    VtkMessageCapture capture;
    CHECK(capture.problem().empty());
    vtkGenericWarningMacro("spacing is unusual"); // an ordinary warning is not a problem
    CHECK(capture.problem().empty());
    vtkGenericWarningMacro("Premature end of file after 100 bytes");
    CHECK_THAT(capture.problem(), Contains("Premature end of file after 100 bytes"));
    vtkOutputWindowDisplayErrorText("first error\n"); // errors win over warnings
    CHECK_THAT(capture.problem(), Contains("first error"));
    CHECK_THAT(capture.problem(), !Contains("Premature"));
    vtkOutputWindowDisplayErrorText("second error\n");
    CHECK_THAT(capture.problem(), Contains("first error"));
  }
  // Nested captures: the inner one gets the messages while it lives, the outer one afterwards.
  VtkMessageCapture outer;
  {
    VtkMessageCapture inner;
    vtkOutputWindowDisplayErrorText("inner error\n");
    CHECK_THAT(inner.problem(), Contains("inner error"));
  }
  CHECK(outer.problem().empty());
  // Another thread (the UI rendering, say) is not captured by this thread's capture.
  std::thread([] { vtkOutputWindowDisplayErrorText("other thread's error (expected on stderr)\n"); }).join();
  CHECK(outer.problem().empty());
}

TEST_CASE("truncation warnings are told from ordinary ones", "[app][vtk-capture]") {
  CHECK(isTruncationWarning("Premature EOF while reading"));
  CHECK(isTruncationWarning("the data is truncated"));
  CHECK(isTruncationWarning("Error reading binary data!"));
  CHECK_FALSE(isTruncationWarning("qform and sform differ"));
  CHECK(cleanVtkMessage("ERROR: In x.cxx, line 12\nvtkNrrdReader (0x1234): bad sizes\n\n") == "bad sizes");
}

TEST_CASE("what a capture holds never reaches stderr, other threads' messages still do", "[app][vtk-capture]") {
  // VTK 9.1's logger echoed every error to stderr before the output window saw it, so a refused
  // file printed VTK's "vtkXMLParser.cxx:375 ERR|" line beside our message. stderr goes to a file
  // here while one message is captured and another is sent from a thread that is not capturing.
  char path[] = "/tmp/voxlab-stderr-XXXXXX";
  const int fd = mkstemp(path);
  REQUIRE(fd >= 0);
  std::fflush(stderr);
  const int saved = dup(2);
  dup2(fd, 2);
  std::string problem;
  {
    VtkMessageCapture capture;
    vtkOutputWindowDisplayErrorText("captured-error-7311\n");
    vtkGenericWarningMacro("captured-warning-7312");
    std::thread([] { vtkOutputWindowDisplayErrorText("other-thread-error-7313\n"); }).join();
    problem = capture.problem();
  }
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  close(fd);
  std::ifstream in(path);
  const std::string printed((std::istreambuf_iterator<char>(in)), {});
  unlink(path);
  CHECK_THAT(problem, Contains("captured-error-7311"));
  CHECK_THAT(printed, !Contains("captured-error-7311") && !Contains("captured-warning-7312"));
  CHECK_THAT(printed, Contains("other-thread-error-7313"));
}
