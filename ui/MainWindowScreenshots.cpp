// The main window's screenshots: File > Save Screenshot (window size, or re-rendered offscreen
// larger) and the --screenshot mode that saves one frame and quits.
#include "MainWindow.h"

#include "ComparisonView.h"
#include "Document.h"
#include "LastFolder.h"
#include "OffscreenRender.h"
#include "ScreenshotDialog.h"
#include "VtkViewport.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QSettings>
#include <QStatusBar>

#include <cstdio>

namespace voxlab {
namespace {
constexpr int kMessageMs = 8000;

QImage toQImage(const RgbImage& rgb) {
  QImage img(rgb.pixels.data(), rgb.width, rgb.height, rgb.width * 3, QImage::Format_RGB888);
  return img.mirrored(false, true); // OpenGL rows run bottom to top
}
} // namespace

void MainWindow::saveScreenshot() {
  const QSize deviceSize = view_->viewport()->size() * view_->viewport()->devicePixelRatioF();
  ScreenshotDialog dialog(view_->layout() == ViewLayout::SideBySide, deviceSize, this);
  if (dialog.exec() != QDialog::Accepted) {
    return;
  }
  const ScreenshotChoice c = dialog.choice();
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save Screenshot"), inLastFolder("voxlab.png"), tr("PNG images (*.png)"));
  if (path.isEmpty()) {
    return;
  }
  rememberFolder(path);
  QImage image;
  if (c.windowSize) {
    image = view_->grab(c.scope);
  } else if (document_->hasVolume()) {
    // Render the same scene again offscreen at the requested size.
    OffscreenRequest req;
    ComparisonScene& scene = view_->scene();
    const bool both = c.scope == ScreenshotScope::WholeView && scene.layout() == ViewLayout::SideBySide;
    const Side first = c.scope == ScreenshotScope::RightSide ? Side::Right : Side::Left;
    req.leftMapper = scene.mapperId(first);
    req.technique[0] = scene.technique(first);
    req.technique[1] = scene.technique(Side::Right);
    req.rightProperty = both ? document_->property(1) : nullptr;
    req.rightMapper = both ? scene.mapperId(Side::Right) : std::string();
    req.width = c.size.width();
    req.height = c.size.height();
    req.camera = scene.camera();
    req.timedFrames = 0;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    OffscreenResult r = renderOffscreen(document_->volume(), document_->property(static_cast<int>(first)), req);
    QApplication::restoreOverrideCursor();
    view_->viewport()->requestRender(); // our GL context was not current while VTK rendered
    if (!r.ok) {
      showError(tr("Screenshot failed"), QString::fromStdString(r.error));
      return;
    }
    image = toQImage(r.image);
  }
  if (image.isNull() || !image.save(path, "PNG")) {
    showError(tr("Screenshot failed"), tr("Could not write %1").arg(path));
    return;
  }
  statusBar()->showMessage(tr("Saved %1 (%2 × %3)").arg(path).arg(image.width()).arg(image.height()), kMessageMs);
}

void MainWindow::finishScreenshotMode() {
  if (screenshotTaken_) {
    return;
  }
  screenshotTaken_ = true;
  const QImage image = view_->grab(ScreenshotScope::WholeView);
  const bool saved = !image.isNull() && image.save(options_.screenshot, "PNG");
  const auto& scene = view_->scene();
  std::printf("screenshot %s: %s, %dx%d, left %s %.1f ms, right %s %.1f ms\n",
              saved ? "saved" : "FAILED", qPrintable(options_.screenshot), image.width(), image.height(),
              scene.mapperId(Side::Left).c_str(), scene.lastFrameMs(Side::Left),
              scene.layout() == ViewLayout::SideBySide ? scene.mapperId(Side::Right).c_str() : "-",
              scene.lastFrameMs(Side::Right));
  std::fflush(stdout);
  QApplication::exit(saved ? 0 : 1);
}

} // namespace voxlab
