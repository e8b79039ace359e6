#include "PluginStatus.h"

#include "vtk/MapperCatalog.h"

#include <QLabel>
#include <QStringList>

namespace voxlab {

QLabel* makePluginStatusLabel(QWidget* parent) {
  const std::vector<PluginProblem>& problems = pluginProblems();
  if (problems.empty()) return nullptr;
  QStringList lines;
  for (const PluginProblem& p : problems) lines << QString::fromStdString(p.message());
  auto* label = new QLabel(parent);
  label->setObjectName("pluginProblems");
  label->setText(QLabel::tr("%n mapper plugin(s) skipped", nullptr, static_cast<int>(problems.size())));
  label->setToolTip(lines.join('\n'));
  label->setStyleSheet("color: #c08000");
  return label;
}

} // namespace voxlab
