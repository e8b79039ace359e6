#pragma once
// One integrator per mode, each integrating one segment [t0, t1] of a ray and compositing its
// result under what the ray has accumulated so far (front to back, premultiplied colour). The
// mode, the sampler and the shading choice are template parameters: the ray caster picks one
// instantiation per side before any ray is cast, so the sample loops hold no mode switch.
// These are the scalar integrators (the oracle of the SIMD packet kernels in core/kernels, and
// the path for the cutting plane and the nearest and cubic filters); one file per mode.
#include "core/integrators/Composite.h"
#include "core/integrators/Iso.h"
#include "core/integrators/Levoy.h"
#include "core/integrators/PreIntegrated.h"
#include "core/integrators/PreIntegratedLevoy.h"
#include "core/integrators/AdaptiveComposite.h"
#include "core/integrators/Projection.h"
#include "core/integrators/Slicer.h"
