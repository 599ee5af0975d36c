// Sampling the sim cache at a frame's time: body poses (positions linearly, rotations by
// slerp) and centre-of-mass tracks. The cache is sampled at its own rate, independent of fps.
#pragma once

#include <string>
#include <vector>

#include "athletics/sim_cache.hpp"
#include "render_math.hpp"

namespace athletics::render {

// Where time t falls among the samples: value = (1 − s)·sample[i0] + s·sample[i1].
struct SampleSpan {
  size_t i0 = 0, i1 = 0;
  double s = 0;
};

// Times outside [time.front(), time.back()] are clamped to the ends (a shutter interval may
// reach a fraction of a sample past the last one). `time` must be non-empty and increasing.
SampleSpan locate(const std::vector<double>& time, double t);

// X_GB of a body at the span: translation lerped, orientation slerped.
Rigid bodyPose(const BodyTrack& body, const SampleSpan& span);

// Row `span` of an [n,3] channel, lerped.
D3 interpolateVec3(const std::vector<double>& channel, const SampleSpan& span);

// Rejects what the renderer cannot draw: no samples, decreasing times, channel lengths that do
// not match, non-finite or non-unit body transforms. Throws InputError naming `cachePath`,
// the actor, the body and the time.
void validateRecording(const SimRecording& recording, const std::string& cachePath);

}  // namespace athletics::render
