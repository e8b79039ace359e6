#pragma once
// Everything a frame needs to know, as plain structs with defaults in the members. The UI and
// the mapper fill a copy; no kernel reads a widget or a global mid-render.
#include <string>

#include "core/Math.h"
#include "core/TransferTable.h"

namespace voxlab::core {

enum class RenderMode { Slicer, Mip, MinIp, Composite, Isosurface, Levoy };
// Reconstruction filters, cheapest first. The cubic ones are for the accuracy study: 64 taps
// per sample and no empty-space skipping.
enum class Interpolation { Nearest, Trilinear, CubicBSpline, CatmullRom };
// Gradient estimators for shading and Levoy's weighting: central differences (Levoy 1988) or
// central differences of the volume smoothed by [1 2 1]/4 across the other two axes (the 3D
// Sobel operator, normalised to the same units), which suppresses noise at a cost in detail;
// or the exact gradient of the reconstruction filter in use at the sample (trilinear's from the
// cell's 8 voxels, the cubic filters' from their 64; nearest falls back to central
// differences), computed per sample on the scalar path (issue 12 item 3).
enum class GradientFilter { Central, Sobel, FilterDerivative };

const char* modeName(RenderMode mode);                     // "composite"
bool parseMode(const std::string& name, RenderMode& mode); // accepts the names above
const char* interpolationName(Interpolation i);            // "nearest", "linear", "bspline", "catmull-rom"
bool parseInterpolation(const std::string& name, Interpolation& i);
const char* gradientFilterName(GradientFilter g);          // "central", "sobel", "derivative"
bool parseGradientFilter(const std::string& name, GradientFilter& g);

// The defaults every layer refers to rather than repeats (app/'s shading settings and presets,
// the VTK-side Technique, the UI through them): defined once, here. The Phong coefficients are
// doubles because app/ holds them as doubles (0.1 stays exactly 0.1 there); Lighting's floats
// are the same numbers rounded.
inline constexpr double kDefaultAmbient = 0.1, kDefaultDiffuse = 0.7, kDefaultSpecular = 0.2,
                        kDefaultSpecularPower = 10.0;
inline constexpr float kDefaultEarlyTerminationAlpha = 0.99f; // stop a ray once it is this opaque

struct Lighting {
  bool shade = false; // Phong shading for iso, composite and Levoy; ignored elsewhere
  float ambient = static_cast<float>(kDefaultAmbient), diffuse = static_cast<float>(kDefaultDiffuse),
        specular = static_cast<float>(kDefaultSpecular), specularPower = static_cast<float>(kDefaultSpecularPower);
};

// Levoy's gradient-magnitude opacity weighting as the course's triangle widget: the apex sits
// at (baseIntensity, gradient 0) and the triangle is `radius` wide (in data values) at the
// largest gradient magnitude of the volume.
struct LevoyParams {
  float baseIntensity = 0.5f;
  float radius = 0.1f;
  Rgba color{1.0f, 1.0f, 1.0f, 0.5f}; // a is the opacity at the apex, per unit distance
};

struct IsoParams {
  float value = 0.5f;
  float r = 1.0f, g = 0.9f, b = 0.8f;
  bool refineHit = true; // bisection/secant between the bracketing samples
};

// One side of the cutting plane (or the whole volume when the plane is off).
struct SideParams {
  RenderMode mode = RenderMode::Composite;
  IsoParams iso;
  LevoyParams levoy;
  Lighting lighting;
  TransferTable transfer; // opacities per unitDistance of world length
};

struct CutPlane {
  bool enabled = false;
  Vec3 point;           // world coordinates
  Vec3 normal{0, 0, 1}; // the side the normal points to uses `front`
};

struct RenderParams {
  SideParams front; // used everywhere when the cutting plane is off
  SideParams back;
  CutPlane plane;
  Interpolation interpolation = Interpolation::Trilinear;
  double step = 1.0;          // world units between samples
  double unitDistance = 1.0;  // world length the table opacities refer to
  float earlyTerminationAlpha = kDefaultEarlyTerminationAlpha; // not in MIP/MinIP
  bool skipEmptySpace = true;
  // Accuracy knobs (issue 5). Opacity correction turns the per-unit-distance opacities into
  // per-step ones (off: the table's opacity is used per sample whatever the step, as a naive
  // caster does). Jitter moves each pixel's compositing samples by a fixed per-pixel fraction
  // of the step (a hash of the pixel, so images stay independent of threads), trading
  // wood-grain aliasing for noise.
  GradientFilter gradientFilter = GradientFilter::Central;
  bool opacityCorrection = true;
  bool jitter = false;
  // Moves every pixel's compositing samples by this fraction of the step (modulo one step), on
  // top of jitter: converging frames average images of several shifts (issue 12 item 4).
  float sampleShift = 0.0f;
  // Composite through a pre-integrated transfer function (core/PreIntegration.h): one lookup
  // per segment between samples instead of one point per step; Levoy through the triangle's
  // closed-form integral (core/LevoyIntegral.h). Scalar path, no empty-space skipping; the
  // other modes ignore it.
  bool preIntegration = false;
  // Composite with an adaptive step (integrators/AdaptiveComposite.h): where a sample's per-step
  // opacity differs from a neighbour's by more than this, its step is split into up to 8
  // sub-samples. 0: off. Scalar path, no empty-space skipping, needs opacity correction.
  float adaptiveStep = 0.0f;
  // Light each of the sample's cell corners with its voxel's normal and interpolate the light
  // (VTK's fixed-point mapper shades encoded normals this way), instead of lighting the
  // interpolated normal. Both paths; the accuracy study's ablation knob (issue 12 item 1).
  bool shadeAtVoxels = false;
  // Run the SIMD packet kernels where they apply (trilinear, no cutting plane); off: the
  // scalar integrators, which the tests keep as the oracle.
  bool simdKernels = true;
};

} // namespace voxlab::core
