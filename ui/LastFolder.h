#pragma once
// Where the file dialogs start: the folder the last of them used (any of them: open, save,
// session, screenshot, transfer function, CSV), kept in QSettings; the home folder at first.
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QString>

namespace voxlab {

inline QString lastFolder() {
  const QString dir = QSettings().value("lastDir").toString();
  return !dir.isEmpty() && QFileInfo(dir).isDir() ? dir : QDir::homePath();
}

// A save dialog's suggestion: `fileName` in the last folder.
inline QString inLastFolder(const QString& fileName) { return QDir(lastFolder()).filePath(fileName); }

// After a dialog returned `path` (a file, or a folder when `isFolder`); an empty path is ignored.
inline void rememberFolder(const QString& path, bool isFolder = false) {
  if (!path.isEmpty()) QSettings().setValue("lastDir", isFolder ? path : QFileInfo(path).absolutePath());
}

} // namespace voxlab
