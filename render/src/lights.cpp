#include "lights.hpp"

#include <cmath>
#include <limits>

namespace athletics::render {
namespace {

enum { kSun, kSky, kPoint, kArea };
constexpr float kInf = std::numeric_limits<float>::infinity();

V3 color(const Light& light) {
  return V3{float(light.color[0]), float(light.color[1]), float(light.color[2])} * float(light.intensity);
}

}  // namespace

V3 sampleCone(V3 axis, float cosMax, float u, float v) {
  const float cosTheta = 1 - u * (1 - cosMax);
  const float sinTheta = std::sqrt(std::max(0.0f, 1 - cosTheta * cosTheta));
  const float phi = float(2 * M_PI) * v;
  V3 t, b;
  basis(axis, t, b);
  return normalize(t * (sinTheta * std::cos(phi)) + b * (sinTheta * std::sin(phi)) + axis * cosTheta);
}

V3 sampleCosine(V3 n, float u, float v) {
  const float r = std::sqrt(u), phi = float(2 * M_PI) * v;
  V3 t, b;
  basis(n, t, b);
  // Unit by construction (t, b, n orthonormal): no normalize (it was a tenth of this function).
  return t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + n * std::sqrt(std::max(0.0f, 1 - u));
}

LightSet::LightSet(const std::vector<Light>& lights) : source_(lights) {
  if (source_.empty()) {
    Light sun;  // the shot defaults: a sun from front-left above
    sun.intensity = 3;
    sun.color = {1.0, 0.95, 0.9};
    Light sky;
    sky.type = "sky";
    sky.color = {0.6, 0.7, 1.0};
    sky.intensity = 0.5;
    source_ = {sun, sky};
  }
  for (const Light& light : source_) {
    Prepared p;
    p.radiance = color(light);
    if (light.type == "sun") {
      p.type = kSun;
      p.direction = -normalize(toV3(light.direction));
      p.cosHalfAngle = float(std::cos(light.angleDeg * M_PI / 360));
    } else if (light.type == "sky") {
      p.type = kSky;
    } else if (light.type == "point") {
      p.type = kPoint;
      p.position = toV3(light.position);
      p.radiance = p.radiance * float(1 / (4 * M_PI));
    } else {
      p.type = kArea;
      p.position = toV3(light.position);
      p.direction = normalize(toV3(light.direction));
      basis(p.direction, p.t, p.b);
      const float half = float(light.size / 2);
      p.t = p.t * half;
      p.b = p.b * half;
      p.area = float(light.size * light.size);
      p.radiance = p.radiance * float(1 / (M_PI * p.area));
    }
    lights_.push_back(p);
  }
}

bool LightSet::isSky(size_t k, V3& radiance) const {
  radiance = lights_[k].radiance;
  return lights_[k].type == kSky;
}

bool LightSet::sample(size_t k, V3 p, V3 n, float u, float v, LightSample& out) const {
  const Prepared& light = lights_[k];
  switch (light.type) {
    case kSun:
      // L = E/Ω over the cone, pdf = 1/Ω: weight = E whatever the angular size.
      out.direction = light.cosHalfAngle < 1 ? sampleCone(light.direction, light.cosHalfAngle, u, v) : light.direction;
      out.distance = kInf;
      out.weight = light.radiance;
      return true;
    case kSky: {
      out.direction = sampleCosine(n, u, v);
      const float cosTheta = dot(out.direction, n);
      if (cosTheta <= 1e-6f) return false;
      out.distance = kInf;
      out.weight = light.radiance * float(M_PI / cosTheta);
      return true;
    }
    case kPoint: {
      const V3 d = light.position - p;
      const float r2 = dot(d, d);
      if (r2 <= 0) return false;
      out.distance = std::sqrt(r2);
      out.direction = d / out.distance;
      out.weight = light.radiance / r2;  // intensity / r² is the irradiance at normal incidence
      return true;
    }
    default: {
      const V3 q = light.position + light.t * (2 * u - 1) + light.b * (2 * v - 1);
      const V3 d = q - p;
      const float r2 = dot(d, d);
      if (r2 <= 0) return false;
      out.distance = std::sqrt(r2);
      out.direction = d / out.distance;
      const float cosLight = -dot(out.direction, light.direction);
      if (cosLight <= 0) return false;  // one-sided: p is behind the emitter
      out.weight = light.radiance * (cosLight * light.area / r2);
      return true;
    }
  }
}

}  // namespace athletics::render
