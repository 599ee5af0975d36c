// Generalized cylinders for the human segment meshes: superelliptic cross-sections lofted
// along a straight axis, radii interpolated (monotone cubic) between keyed sections, rounded
// or flat end caps. Closed and outward-oriented by construction.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "athletics/mesh.hpp"

namespace athletics::generator {

using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalize(const Vec3& a) { return (1.0 / norm(a)) * a; }

// One keyed cross-section. Radii and offsets in metres for the reference stature; `front` is
// along +u, `back` along -u, `lateral` along +v, `medial` along -v.
struct Section {
  double t = 0;  // 0 at the loft start, 1 at its end
  double front = 0, back = 0, lateral = 0, medial = 0;
  double cu = 0, cv = 0;  // centre offset along u and v
  double exponent = 2;    // superellipse exponent (2 = ellipse, larger = boxier)
};

// A smooth radial bump (nose, kneecap...) added to the surface.
struct Bump {
  double t = 0, thetaDeg = 0;  // centre: axis parameter and angle from +u towards +v
  double amplitude = 0;        // m (reference stature), outward
  double sigmaT = 0.05, sigmaThetaDeg = 20;
};

struct Shape {
  std::vector<Section> sections;
  double cap0 = 0, cap1 = 0;  // rounded-cap lengths (m, reference stature) at t = 0 and t = 1
  std::vector<Bump> bumps;
  int rings = 48, around = 48;
};

struct Loft {
  Vec3 start{}, end{};  // axis ends, model frame
  Vec3 u{}, v{};        // unit vectors perpendicular to the axis
  Shape shape;
  double scale = 1;     // multiplies radii, offsets, bumps and cap lengths
  double radiusScale = 1;  // extra factor on radii and bumps only (mass calibration)
  bool sole = false;    // centre lifted by the back radius so the -u extreme lies on the axis

  // Surface point at axis parameter t and angle theta (radians, from +u towards +v).
  Vec3 point(double t, double theta) const;
  // Centre of the cross-section at t.
  Vec3 centre(double t) const { return point(t, 0, true); }
  // Outward unit normal at (t, theta), by finite differences.
  Vec3 normal(double t, double theta) const;
  // Mesh of the part t0..t1; each end is rounded (pole) if its cap is rounded and the end
  // is at 0 or 1, otherwise closed by a flat fan.
  TriangleMesh mesh(double t0 = 0, double t1 = 1) const;

 private:
  Vec3 point(double t, double theta, bool centreOnly) const;
  double capFactor(double t) const;
};

}  // namespace athletics::generator
