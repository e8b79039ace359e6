#pragma once
// `voxlab bench speed`: our ray caster against VTK's mappers on every scene x mode, in one
// process, at the same step, camera, light, transfer function and image size, both mappers'
// frames interleaved (A B A B after a warm-up frame each). Prints Markdown (and writes
// speed.md + speed.json with --out DIR); a progress line per row on stderr. It measures and
// never asserts: the targets of issue 9 are read off its table.
#include <cstddef>
#include <string>
#include <vector>

#include "core/RenderStats.h"
#include "core/SamplerCeiling.h"

namespace voxlab {

struct SpeedOptions {
  int frames = 5;               // timed frames per side after the warm-up
  int width = 512, height = 512; // per side
  std::vector<std::string> scenes, modes; // empty: all
  bool quick = false;   // one scene, 2 frames
  bool scaling = false; // also the cost against pixels, volume size and step
  std::string outDir;   // empty: stdout only
};

struct FrameTimes {
  double median = 0, min = 0, max = 0; // ms
  std::vector<double> frames;
};
FrameTimes summarize(const std::vector<double>& frames);

struct SpeedRow {
  std::string scene, preset, mode; // mode as our mapper renders it
  std::string vtkMapper, vtkMode;  // VTK's side: "fixedpoint", "composite + gradient opacity"
  bool ok = false;
  std::string error;
  double step = 0; // world units, both sides
  double stepVoxels = 0;
  FrameTimes ours, vtk;
  double ratio = 0; // VTK median / our median: > 1 means ours is faster
  core::RenderStats stats; // our last frame
  double nsPerSample = 0;  // our wall ms x threads / samples interpolated
  double ceilingPercent = 0; // ceiling ns per sample / ours, in %
  double oursBytesPerVoxel = 0;
  double vtkBytesPerVoxel = -1; // -1: not on the CPU (the GPU mapper's texture)
  long long voxels = 0;
};

struct ScalingRow {
  std::string axis;  // "pixels", "volume", "step"
  std::string value; // "512x512", "256^3", "0.5 voxel"
  bool ok = false;
  std::string error;
  FrameTimes ours, vtk;
  double ratio = 0;
  core::RenderStats stats;
};

struct MachineInfo {
  std::string cpu;
  int cores = 0;
  int smpThreads = 0;     // vtkSMPTools' threads, which our mapper uses
  std::string smpBackend;
  int fixedPointThreads = 0; // vtkMultiThreader's default, which the fixed-point mapper uses
  core::SamplerCeiling ceiling;
};
MachineInfo describeMachine(bool measureCeiling);

// Bytes per voxel that VTK 9.1's fixed-point mapper allocates besides the scalars, as its source
// does: a 2-byte encoded normal and a 1-byte gradient magnitude per voxel when shading or
// gradient opacity is on (composite), plus its min/max volume of three uint16 per 4^3 block.
double fixedPointBytesPerVoxel(const int dims[3], bool gradients);

struct SpeedReport {
  SpeedOptions options;
  MachineInfo machine;
  std::vector<SpeedRow> rows;
  std::vector<ScalingRow> scaling;
  std::vector<std::string> notes; // scenes skipped and why
};
std::string speedMarkdown(const SpeedReport& report);
std::string speedJson(const SpeedReport& report);

std::string speedUsage();
int runSpeedBench(const std::vector<std::string>& args);

} // namespace voxlab
