#pragma once
// The status-bar note of mapper plugins that were skipped (MapperCatalog's pluginProblems):
// a short text, the file and reason of each in its tooltip. Null when every plugin loaded.
class QLabel;
class QWidget;

namespace voxlab {

QLabel* makePluginStatusLabel(QWidget* parent);

} // namespace voxlab
