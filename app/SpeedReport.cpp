// The tables and the machine of `voxlab bench speed` (SpeedBench.h); the runner is SpeedBench.cpp.
#include "SpeedBench.h"
#include "vtk/BuiltinMappers.h"

// VTK's SMP header (TBB) before Qt's: Qt's `emit` macro breaks TBB's profiling header.
#include <vtkMultiThreader.h>
#include <vtkSMPTools.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

namespace voxlab {

FrameTimes summarize(const std::vector<double>& frames) {
  FrameTimes t;
  t.frames = frames;
  if (frames.empty()) return t;
  std::vector<double> s = frames;
  std::sort(s.begin(), s.end());
  t.min = s.front();
  t.max = s.back();
  t.median = s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
  return t;
}

MachineInfo describeMachine(bool measureCeiling) {
  MachineInfo m;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) m.cpu = line.substr(line.find_first_not_of(' ', colon + 1));
      break;
    }
  }
  if (m.cpu.empty()) m.cpu = "unknown CPU";
  m.cores = static_cast<int>(std::thread::hardware_concurrency());
  m.smpThreads = vtkSMPTools::GetEstimatedNumberOfThreads();
  m.smpBackend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
  m.fixedPointThreads = vtkMultiThreader::GetGlobalDefaultNumberOfThreads();
  if (measureCeiling) m.ceiling = core::measureSamplerCeiling();
  return m;
}

double fixedPointBytesPerVoxel(const int dims[3], bool gradients) {
  // vtkFixedPointVolumeRayCastMapper (VTK 9.1): GradientNormal is unsigned short and
  // GradientMagnitude unsigned char per voxel and component; MinMaxVolume holds three unsigned
  // short (min, max, max gradient magnitude) per 4^3 block and component.
  const double voxels = static_cast<double>(dims[0]) * dims[1] * dims[2];
  if (voxels <= 0) return 0;
  double blocks = 1;
  for (int i = 0; i < 3; ++i) blocks *= ((std::max(1, dims[i]) - 1) / 4 + 1);
  return (gradients ? 3.0 : 0.0) + 6.0 * blocks / voxels;
}

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string millions(std::uint64_t n) { return fmt("%.2f", static_cast<double>(n) / 1e6); }

std::string header(const SpeedReport& r) {
  const MachineInfo& m = r.machine;
  std::string s = "# voxlab bench speed\n\n";
  s += "Machine: " + m.cpu + ", " + std::to_string(m.cores) + " cores; VTK SMP back-end " + m.smpBackend + " with " +
       std::to_string(m.smpThreads) + " threads (our mapper), vtkMultiThreader " +
       std::to_string(m.fixedPointThreads) + " threads (fixed-point mapper).\n";
  if (m.ceiling.samples > 0) {
    s += "Sampler ceiling (core::measureSamplerCeiling, measured at the start of this run): " +
         fmt("%.2f", m.ceiling.nsPerSample) + " ns per trilinear sample on one core (" + m.ceiling.target + ", " +
         std::to_string(m.ceiling.samples) + " samples).\n";
  }
  s += "\nEach side " + std::to_string(r.options.width) + "x" + std::to_string(r.options.height) +
       " pixels, same camera (placeCamera), light, transfer function and step on both sides, interactive "
       "adjustment off. Both mappers render in every window frame (ours, then VTK's): one warm-up frame, then " +
       std::to_string(r.options.frames) + " timed frames each, interleaved; median [min-max] wall ms.\n\n";
  s += "- **VTK/ours**: VTK's median over ours; above 1 ours is faster, 3 is the target of issue 9. **(min)**: "
       "the same for each side's fastest frame, which other work on a shared machine disturbs least.\n"
       "- **M stepped / skipped / interp. / contrib.**: our last frame's samples (millions): sample positions "
       "along the rays, of those jumped over by empty-space skipping, values interpolated, samples that changed "
       "the pixel; **early**: rays ended by early termination (thousands).\n"
       "- **ns/sample** = our median wall ms x " +
       std::to_string(m.smpThreads) +
       " threads / samples interpolated: the cost of one interpolated sample, everything else of the frame "
       "included. **% ceiling** = the ceiling's ns per sample / ours.\n"
       "- **B/voxel**: bytes per voxel of derived data besides the scalars. Ours: "
       "RayCastMapper::GetDerivedBytes() / voxels. Fixed-point: from what VTK 9.1's source allocates (2-byte "
       "encoded normal + 1-byte gradient magnitude per voxel when shading or gradient opacity is on, plus a "
       "min/max volume of three uint16 per 4^3 block). GPU: a texture on the GPU, not counted.\n"
       "- iso runs against the GPU mapper's isosurface blend (llvmpipe without a GPU) at the same iso value; "
       "Levoy against the fixed-point mapper compositing with a gradient-opacity function, VTK's nearest "
       "equivalent.\n\n";
  return s;
}

} // namespace

std::string speedMarkdown(const SpeedReport& r) {
  std::string s = header(r);
  s += "| scene | mode | VTK side | step | ours ms | VTK ms | VTK/ours | VTK/ours (min) | M stepped | M skipped | "
       "M interp. | M contrib. | k early | ns/sample | % ceiling | ours B/voxel | VTK B/voxel |\n";
  s += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto times = [](const FrameTimes& t) {
    return fmt("%.1f", t.median) + " [" + fmt("%.1f", t.min) + "-" + fmt("%.1f", t.max) + "]";
  };
  for (const SpeedRow& row : r.rows) {
    if (!row.ok) {
      s += "| " + row.scene + " | " + row.mode + " | " + row.vtkMapper + " | FAILED: " + row.error +
           " | | | | | | | | | | | | | |\n";
      continue;
    }
    const core::RenderStats& st = row.stats;
    s += "| " + row.scene + " | " + row.mode + " | " + row.vtkMapper + " " + row.vtkMode + " | " +
         fmt("%.3g", row.step) + " (" + fmt("%.2g", row.stepVoxels) + " vx) | " + times(row.ours) + " | " +
         times(row.vtk) + " | " + fmt("%.2f", row.ratio) + " | " +
         fmt("%.2f", row.ours.min > 0 ? row.vtk.min / row.ours.min : 0.0) + " | " + millions(st.samplesStepped) + " | " +
         millions(st.samplesSkipped) + " | " + millions(st.samplesInterpolated) + " | " +
         millions(st.samplesContributing) + " | " + fmt("%.1f", st.raysEndedEarly / 1e3) + " | " +
         (row.nsPerSample > 0 ? fmt("%.1f", row.nsPerSample) : "-") + " | " +
         (row.ceilingPercent > 0 ? fmt("%.0f%%", row.ceilingPercent) : "-") + " | " +
         fmt("%.2f", row.oursBytesPerVoxel) + " | " +
         (row.vtkBytesPerVoxel >= 0 ? fmt("%.2f", row.vtkBytesPerVoxel) : "GPU") + " |\n";
  }
  if (!r.scaling.empty()) {
    s += "\n## How the cost grows (ours against fixed-point, composite, Marschner-Lobb)\n\n"
         "Pixels per side on 256^3 at half a voxel; volume size at 512x512 and half a voxel; step at 512x512 on "
         "256^3. Median [min-max] ms.\n";
    std::string axis;
    for (const ScalingRow& row : r.scaling) {
      if (row.axis != axis) {
        axis = row.axis;
        s += "\n| " + axis + " | ours ms | fixed-point ms | fixed-point/ours | M stepped | M interp. |\n|---|---|---|---|---|---|\n";
      }
      if (!row.ok) {
        s += "| " + row.value + " | FAILED: " + row.error + " | | | | |\n";
        continue;
      }
      s += "| " + row.value + " | " + times(row.ours) + " | " + times(row.vtk) + " | " + fmt("%.2f", row.ratio) +
           " | " + millions(row.stats.samplesStepped) + " | " + millions(row.stats.samplesInterpolated) + " |\n";
    }
  }
  bool uncounted = false;
  for (const SpeedRow& row : r.rows) uncounted |= row.ok && row.stats.samplesStepped > 0 && row.stats.samplesInterpolated == 0;
  if (uncounted) {
    s += "\nSamples skipped, interpolated and contributing and rays ended early read 0 where our kernels do not "
         "count them (the scalar kernels of this build count only samples stepped); ns/sample and % ceiling "
         "need samples interpolated and show '-' there.\n";
  }
  for (const std::string& n : r.notes) s += "\n" + n + "\n";
  return s;
}

namespace {
QJsonObject timesJson(const FrameTimes& t) {
  QJsonArray frames;
  for (double f : t.frames) frames.append(f);
  return {{"median_ms", t.median}, {"min_ms", t.min}, {"max_ms", t.max}, {"frames_ms", frames}};
}
QJsonObject statsJson(const core::RenderStats& s) {
  return {{"rays", static_cast<double>(s.rays)},
          {"samples_stepped", static_cast<double>(s.samplesStepped)},
          {"samples_skipped", static_cast<double>(s.samplesSkipped)},
          {"samples_interpolated", static_cast<double>(s.samplesInterpolated)},
          {"samples_contributing", static_cast<double>(s.samplesContributing)},
          {"rays_ended_early", static_cast<double>(s.raysEndedEarly)}};
}
QString q(const std::string& s) { return QString::fromStdString(s); }
} // namespace

std::string speedJson(const SpeedReport& r) {
  const MachineInfo& m = r.machine;
  QJsonObject machine{{"cpu", q(m.cpu)},
                      {"cores", m.cores},
                      {"smp_backend", q(m.smpBackend)},
                      {"smp_threads", m.smpThreads},
                      {"fixedpoint_threads", m.fixedPointThreads},
                      {"ceiling_ns_per_sample", m.ceiling.nsPerSample},
                      {"ceiling_samples", static_cast<double>(m.ceiling.samples)},
                      {"ceiling_target", q(m.ceiling.target)}};
  QJsonArray rows;
  for (const SpeedRow& row : r.rows) {
    QJsonObject o{{"scene", q(row.scene)},       {"preset", q(row.preset)},  {"mode", q(row.mode)},
                  {"vtk_mapper", q(row.vtkMapper)}, {"vtk_mode", q(row.vtkMode)}, {"ok", row.ok}};
    if (!row.ok) {
      o["error"] = q(row.error);
    } else {
      o["step_world"] = row.step;
      o["step_voxels"] = row.stepVoxels;
      o["ours"] = timesJson(row.ours);
      o["vtk"] = timesJson(row.vtk);
      o["vtk_over_ours"] = row.ratio;
      o["vtk_over_ours_min"] = row.ours.min > 0 ? row.vtk.min / row.ours.min : 0.0;
      o["ours_stats"] = statsJson(row.stats);
      o["ns_per_interpolated_sample"] = row.nsPerSample;
      o["percent_of_ceiling"] = row.ceilingPercent;
      o["voxels"] = static_cast<double>(row.voxels);
      o["ours_derived_bytes_per_voxel"] = row.oursBytesPerVoxel;
      if (row.vtkBytesPerVoxel >= 0) o["vtk_derived_bytes_per_voxel_from_source"] = row.vtkBytesPerVoxel;
    }
    rows.append(o);
  }
  QJsonArray scaling;
  for (const ScalingRow& row : r.scaling) {
    QJsonObject o{{"axis", q(row.axis)}, {"value", q(row.value)}, {"ok", row.ok}};
    if (!row.ok) {
      o["error"] = q(row.error);
    } else {
      o["ours"] = timesJson(row.ours);
      o[mapper_id::kFixedPoint] = timesJson(row.vtk);
      o["fixedpoint_over_ours"] = row.ratio;
      o["ours_stats"] = statsJson(row.stats);
    }
    scaling.append(o);
  }
  QJsonArray notes;
  for (const std::string& n : r.notes) notes.append(q(n));
  const QJsonObject root{{"machine", machine},
                         {"width", r.options.width},
                         {"height", r.options.height},
                         {"frames", r.options.frames},
                         {"ns_per_sample_formula", "median wall ms x smp_threads / samples_interpolated"},
                         {"rows", rows},
                         {"scaling", scaling},
                         {"notes", notes}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

} // namespace voxlab
