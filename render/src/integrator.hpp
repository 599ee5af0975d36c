// Per-pixel light transport: direct lighting from every light with shadow rays (next-event
// estimation) at each vertex, plus up to `maxBounces` diffuse (cosine-sampled) bounces whose
// contributions are clamped against fireflies. The sky is reached only through its light
// samples, so a bounce ray that escapes adds nothing (no double counting).
#pragma once

#include <cstdint>

#include "camera.hpp"
#include "lights.hpp"
#include "materials.hpp"
#include "scene.hpp"

namespace athletics::render {

struct IntegratorSettings {
  int samplesPerPixel = 16;
  int maxBounces = 1;
  // A bounce's contribution to one sample is clamped to this radiance per channel: it removes
  // fireflies from small bright paths at the cost of a little energy (docs/render.md).
  float indirectClamp = 1.0f;
  int frame = 0;                  // seeds the samplers
};

struct PixelResult {
  V3 rgb;                         // linear radiance, filtered mean over the samples
  float alpha = 0;                // fraction of samples that hit geometry
  // From the first camera sample's primary hit (its jittered position, lens point and time):
  float depth = 0;                // distance along the camera axis, m; +inf where nothing is hit
  V3 normal, position;            // world; 0 where nothing is hit
  uint32_t id = 0;                // object index + 1; 0 = nothing
  uint64_t rays = 0;              // rays traced for this pixel
};

class Integrator {
 public:
  Integrator(const Scene& scene, const LightSet& lights, const std::vector<Material>& materials, const Lens& lens,
             IntegratorSettings settings);
  PixelResult pixel(int x, int y) const;

 private:
  // Light arriving along `direction` from the primary hit `hit` (already intersected).
  V3 radiance(Hit hit, V3 direction, float time, const class PixelSampler& sampler, uint32_t index,
              uint64_t& rays) const;
  V3 direct(const Hit& hit, V3 wo, float time, const PixelSampler& sampler, uint32_t index, uint32_t dimension,
            uint64_t& rays) const;
  const Scene& scene_;
  const LightSet& lights_;
  const std::vector<Material>& materials_;
  const Lens& lens_;
  IntegratorSettings settings_;
  V3 background_;                 // the sky's radiance seen directly (sum of sky lights)
};

// Diffuse + GGX glossy BRDF value f(wi, wo) about the shading normal n (both unit, pointing
// away from the surface). With specular = 0 it is exactly albedo/π.
V3 evaluateBrdf(const Material& m, V3 n, V3 wi, V3 wo);

// The glossy layer alone, importance sampled: picks wi by sampling the GGX normal
// distribution and returns f_glossy·cosθ/pdf (0 if wi falls below the surface).
float sampleGlossy(const Material& m, V3 n, V3 wo, float u, float v, V3& wi);

}  // namespace athletics::render
