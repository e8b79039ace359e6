#include "AccuracyReport.h"

#include "AccuracyPlot.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QSysInfo>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace voxlab {

namespace {

QJsonObject toJson(const AccuracyPoint& p) {
  return QJsonObject{{"dataset", QString::fromStdString(p.dataset)},
                     {"mode", QString::fromStdString(p.mode)},
                     {"mapper", QString::fromStdString(p.mapper)},
                     {"variant", QString::fromStdString(p.variant)},
                     {"interpolation", QString::fromStdString(p.interpolation)},
                     {"step_voxels", p.stepVoxels},
                     {"ms", p.ms},
                     {"psnr_db", std::isfinite(p.psnr) ? p.psnr : 999.0},
                     {"ssim_lab", p.ssim},
                     {"mean_delta_e", p.meanDeltaE},
                     {"max_delta_e", p.maxDeltaE},
                     {"pareto", p.pareto}};
}

bool writeFile(const QString& path, const QByteArray& bytes, std::string& error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    error = "cannot write " + path.toStdString() + ": " + f.errorString().toStdString();
    return false;
  }
  return true;
}

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '-';
  return out;
}

} // namespace

std::string accuracyCsv(const std::vector<AccuracyPoint>& points) {
  std::ostringstream csv;
  csv << "dataset,mode,mapper,variant,interpolation,step_voxels,ms,psnr_db,ssim_lab,mean_delta_e,max_delta_e,pareto\n";
  for (const AccuracyPoint& p : points) {
    csv << '"' << p.dataset << "\"," << p.mode << ',' << p.mapper << ",\"" << p.variant << "\"," << p.interpolation
        << ',' << p.stepVoxels << ',' << p.ms << ',' << p.psnr << ',' << p.ssim << ',' << p.meanDeltaE << ','
        << p.maxDeltaE << ',' << (p.pareto ? 1 : 0) << '\n';
  }
  return csv.str();
}

bool writeAccuracyCsv(const std::vector<AccuracyPoint>& points, const std::string& path, std::string& error) {
  return writeFile(QString::fromStdString(path), QByteArray::fromStdString(accuracyCsv(points)), error);
}

std::string accuracyFileStem(const std::string& dataset, const std::string& mode) {
  return slug(dataset) + "-" + mode;
}

bool writeAccuracyReport(const std::string& outDir, const StudyOptions& study,
                         const std::vector<AccuracyPoint>& points,
                         const std::vector<AccuracyReference>& referenceRenders, std::string& error) {
  // Tables.
  QJsonArray references;
  for (const AccuracyReference& r : referenceRenders) {
    references.append(QJsonObject{{"dataset", QString::fromStdString(r.dataset)},
                                  {"mode", QString::fromStdString(r.mode)},
                                  {"seconds", r.seconds},
                                  {"exact_field", r.exactField},
                                  {"rays_per_pixel", r.supersample * r.supersample},
                                  {"step_scale", r.stepScale},
                                  {"variants", QString::fromStdString(r.variants)}});
  }
  QJsonArray rows;
  for (const AccuracyPoint& p : points) rows.append(toJson(p));
  const QJsonObject doc{{"generated", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                        {"machine", QSysInfo::prettyProductName() + " " + QSysInfo::currentCpuArchitecture()},
                        {"size", QJsonArray{study.width, study.height}},
                        {"frames", study.frames},
                        {"references", references},
                        {"results", rows}};
  const QString out = QString::fromStdString(outDir);
  if (!writeFile(out + "/accuracy.csv", QByteArray::fromStdString(accuracyCsv(points)), error) ||
      !writeFile(out + "/accuracy.json", QJsonDocument(doc).toJson(), error)) {
    return false;
  }
  // One plot per data set and mode, the fronts as text, and all of it as Markdown tables.
  std::ostringstream md;
  md << "Size " << study.width << "x" << study.height << ", median of " << study.frames
     << " frames; error against the reference (" << study.refSupersample << "x" << study.refSupersample
     << " rays per pixel, step " << study.refStepScale << " of a quarter voxel, unless the scene says otherwise)."
     << " * = on the Pareto front.\n";
  std::vector<std::pair<std::string, std::string>> groups;
  for (const AccuracyPoint& p : points) {
    if (std::find(groups.begin(), groups.end(), std::make_pair(p.dataset, p.mode)) == groups.end())
      groups.emplace_back(p.dataset, p.mode);
  }
  for (const auto& [dataset, mode] : groups) {
    std::vector<AccuracyPoint> g;
    for (const AccuracyPoint& p : points)
      if (p.dataset == dataset && p.mode == mode) g.push_back(p);
    const std::string file = outDir + "/" + accuracyFileStem(dataset, mode) + ".png";
    if (!writeAccuracyPlot(g, dataset + ", " + mode + ": mean dE76 against the reference vs frame time", file, error)) {
      return false;
    }
    std::sort(g.begin(), g.end(), [](const AccuracyPoint& a, const AccuracyPoint& b) { return a.ms < b.ms; });
    std::printf("\nPareto front, %s, %s (ms -> mean dE):\n", dataset.c_str(), mode.c_str());
    for (const AccuracyPoint& p : g)
      if (p.pareto) std::printf("  %8.1f ms  %6.2f  %s\n", p.ms, p.meanDeltaE, p.variant.c_str());
    md << "\n### " << dataset << ", " << mode << "\n\n";
    for (const AccuracyReference& r : referenceRenders) {
      if (r.dataset != dataset || r.mode != mode) continue;
      char line[256];
      std::snprintf(line, sizeof line, "Reference %.1f s, %dx%d rays per pixel, step %g of a quarter voxel; %s variant set.\n\n",
                    r.seconds, r.supersample, r.supersample, r.stepScale, r.variants.c_str());
      md << line;
    }
    md << "| configuration | ms | mean dE76 | PSNR dB | SSIM (Lab) | front |\n"
       << "|---|---|---|---|---|---|\n";
    for (const AccuracyPoint& p : g) {
      char row[256];
      std::snprintf(row, sizeof row, "| %s | %.1f | %.2f | %.1f | %.4f | %s |\n", p.variant.c_str(), p.ms, p.meanDeltaE,
                    p.psnr, p.ssim, p.pareto ? "*" : "");
      md << row;
    }
  }
  if (!writeFile(out + "/accuracy.md", QByteArray::fromStdString(md.str()), error)) {
    return false;
  }
  std::printf("\nwrote %s/accuracy.csv, accuracy.json, accuracy.md and %zu plots\n", outDir.c_str(), groups.size());
  return true;
}

} // namespace voxlab
