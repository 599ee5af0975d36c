// Small vector, quaternion and rigid-transform types for the renderer. Float vectors for
// everything Embree touches (it is single precision); double for cache interpolation, which
// accumulates over many samples.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace athletics::render {

struct V3 {
  float x = 0, y = 0, z = 0;
  V3() = default;
  constexpr V3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
  float operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(V3 a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(V3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline V3 operator*(float s, V3 a) { return a * s; }
inline V3 operator*(V3 a, V3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline V3 operator/(V3 a, float s) { return a * (1.0f / s); }
inline V3& operator+=(V3& a, V3 b) { return a = a + b; }
inline float dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float length(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 normalize(V3 a) {
  const float l = length(a);
  return l > 0 ? a / l : V3{0, 0, 1};
}
inline float maxComponent(V3 a) { return std::max(a.x, std::max(a.y, a.z)); }
inline bool isFinite(V3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

// An orthonormal basis around n (Duff et al. 2017, "Building an orthonormal basis, revisited"):
// branch-free and continuous except at one pole, so no seams in shading.
inline void basis(V3 n, V3& t, V3& b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

using D3 = std::array<double, 3>;

// Unit quaternion w, x, y, z (the sim cache's order): world-from-body rotation.
struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

inline Quat normalize(Quat q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return n > 0 ? Quat{q.w / n, q.x / n, q.y / n, q.z / n} : Quat{};
}

// Spherical linear interpolation along the shorter arc (q and −q are the same rotation; the
// cache may switch sign between samples). Falls back to normalised lerp when nearly parallel,
// where slerp's sin(θ) division loses precision.
inline Quat slerp(Quat a, Quat b, double s) {
  double c = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  if (c < 0) {
    b = {-b.w, -b.x, -b.y, -b.z};
    c = -c;
  }
  double wa = 1 - s, wb = s;
  if (c < 0.9995) {
    const double theta = std::acos(c);
    const double sinTheta = std::sin(theta);
    wa = std::sin((1 - s) * theta) / sinTheta;
    wb = std::sin(s * theta) / sinTheta;
  }
  return normalize(Quat{wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z});
}

inline D3 rotate(const Quat& q, const D3& v) {
  // v' = v + 2w (u × v) + 2 u × (u × v), u = (x, y, z)
  const D3 u{q.x, q.y, q.z};
  const D3 t{2 * (u[1] * v[2] - u[2] * v[1]), 2 * (u[2] * v[0] - u[0] * v[2]), 2 * (u[0] * v[1] - u[1] * v[0])};
  return {v[0] + q.w * t[0] + (u[1] * t[2] - u[2] * t[1]), v[1] + q.w * t[1] + (u[2] * t[0] - u[0] * t[2]),
          v[2] + q.w * t[2] + (u[0] * t[1] - u[1] * t[0])};
}

// A rigid transform with uniform-or-not scale applied first (props only): x ↦ R (S x) + p.
struct Rigid {
  Quat rotation;
  D3 translation{0, 0, 0};
  D3 scale{1, 1, 1};

  D3 apply(const D3& v) const {
    const D3 r = rotate(rotation, {v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]});
    return {r[0] + translation[0], r[1] + translation[1], r[2] + translation[2]};
  }
  // Normals transform with the inverse transpose: (R S⁻¹) n.
  V3 applyNormal(V3 n) const {
    const D3 r = rotate(rotation, {n.x / scale[0], n.y / scale[1], n.z / scale[2]});
    return normalize(V3{float(r[0]), float(r[1]), float(r[2])});
  }
  // Column-major 3x4 matrix (Embree's RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR).
  std::array<float, 12> matrix() const {
    std::array<float, 12> m{};
    for (int c = 0; c < 3; ++c) {
      D3 e{0, 0, 0};
      e[c] = scale[c];
      const D3 col = rotate(rotation, e);
      for (int r = 0; r < 3; ++r) m[c * 3 + r] = float(col[r]);
    }
    for (int r = 0; r < 3; ++r) m[9 + r] = float(translation[r]);
    return m;
  }
};

// Interpolates two rigid poses: translation linearly, rotation by slerp (scale is constant).
inline Rigid interpolate(const Rigid& a, const Rigid& b, double s) {
  Rigid r = a;
  r.rotation = slerp(a.rotation, b.rotation, s);
  for (int k = 0; k < 3; ++k) r.translation[k] = (1 - s) * a.translation[k] + s * b.translation[k];
  return r;
}

inline V3 toV3(const D3& d) { return {float(d[0]), float(d[1]), float(d[2])}; }

}  // namespace athletics::render
