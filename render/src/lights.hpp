// The shot's lights as next-event-estimation samplers: sun (a cone of the sun's angular
// diameter: soft shadows), sky (constant radiance over the upper and lower sphere, sampled
// cosine-weighted around the normal), point (radiant power, inverse square), area (a one-sided
// square facing `direction`, Lambertian, total power `intensity`).
#pragma once

#include <vector>

#include "athletics/shot.hpp"
#include "render_math.hpp"

namespace athletics::render {

struct LightSample {
  V3 direction;       // unit, from the shaded point toward the light
  float distance;     // to the light along `direction`, m; infinity for sun and sky
  V3 weight;          // radiance / pdf(solid angle): the estimate is f · cosθ · weight
};

class LightSet {
 public:
  // An empty list gets the default rig (docs/render.md): a sun and a pale sky.
  explicit LightSet(const std::vector<Light>& lights);

  size_t size() const { return lights_.size(); }
  // One sample of light k seen from point p with shading normal n; (u, v) in [0,1)².
  // Returns false when the light cannot reach p (behind an area light, zero power).
  bool sample(size_t k, V3 p, V3 n, float u, float v, LightSample& out) const;
  const std::vector<Light>& lights() const { return source_; }
  // The sky's constant radiance (linear RGB) if light k is a sky, else nothing: the integrator
  // samples a sky's glossy reflection from the BRDF instead (a cosine sample would find the
  // narrow lobe rarely and brightly: fireflies).
  bool isSky(size_t k, V3& radiance) const;

 private:
  struct Prepared {
    int type = 0;           // kSun, kSky, kPoint, kArea
    V3 radiance;            // sun: irradiance E·color (W/m²); sky: L·color; point: Φ/(4π)·color;
                            // area: L = Φ/(πA)·color
    V3 direction;           // sun: toward the sun (unit); area: its facing normal
    V3 position, t, b;      // point, area (t, b: half-edge vectors of the square)
    float cosHalfAngle = 1; // sun cone
    float area = 0;
  };
  std::vector<Light> source_;
  std::vector<Prepared> lights_;
};

// Uniform point in the cone of directions within acos(cosMax) of `axis`.
V3 sampleCone(V3 axis, float cosMax, float u, float v);
// Cosine-weighted direction about n (pdf cosθ/π).
V3 sampleCosine(V3 n, float u, float v);

}  // namespace athletics::render
