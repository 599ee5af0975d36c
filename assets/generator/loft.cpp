#include "loft.hpp"

#include <algorithm>

namespace athletics::generator {
namespace {

// Fritsch–Carlson monotone cubic interpolation: smooth profiles without overshoot between
// the keyed sections (an overshoot would put bulges where the table has none).
double pchip(const std::vector<double>& x, const std::vector<double>& y, double t) {
  const size_t n = x.size();
  if (n == 1 || t <= x.front()) return y.front();
  if (t >= x.back()) return y.back();
  std::vector<double> delta(n - 1), slope(n);
  for (size_t k = 0; k + 1 < n; ++k) delta[k] = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
  slope[0] = delta[0];
  slope[n - 1] = delta[n - 2];
  for (size_t k = 1; k + 1 < n; ++k) {
    if (delta[k - 1] * delta[k] <= 0) {
      slope[k] = 0;
    } else {
      const double w1 = 2 * (x[k + 1] - x[k]) + (x[k] - x[k - 1]);
      const double w2 = (x[k + 1] - x[k]) + 2 * (x[k] - x[k - 1]);
      slope[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
    }
  }
  size_t k = 0;
  while (t > x[k + 1]) ++k;
  const double h = x[k + 1] - x[k], s = (t - x[k]) / h;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * y[k] + h10 * h * slope[k] + h01 * y[k + 1] + h11 * h * slope[k + 1];
}

double signedPow(double value, double exponent) {
  return value >= 0 ? std::pow(value, exponent) : -std::pow(-value, exponent);
}

Section interpolate(const std::vector<Section>& sections, double t) {
  std::vector<double> x;
  for (const auto& s : sections) x.push_back(s.t);
  auto field = [&](double Section::*member) {
    std::vector<double> y;
    for (const auto& s : sections) y.push_back(s.*member);
    return pchip(x, y, t);
  };
  Section out;
  out.t = t;
  out.front = field(&Section::front);
  out.back = field(&Section::back);
  out.lateral = field(&Section::lateral);
  out.medial = field(&Section::medial);
  out.cu = field(&Section::cu);
  out.cv = field(&Section::cv);
  out.exponent = field(&Section::exponent);
  return out;
}

}  // namespace

double Loft::capFactor(double t) const {
  const double length = norm(end - start);
  const double s = t * length;
  const double c0 = shape.cap0 * scale, c1 = shape.cap1 * scale;
  double f = 1;
  if (c0 > 0 && s < c0) f *= std::sqrt(std::max(0.0, 1 - std::pow((c0 - s) / c0, 2)));
  if (c1 > 0 && length - s < c1) f *= std::sqrt(std::max(0.0, 1 - std::pow((c1 - (length - s)) / c1, 2)));
  return f;
}

Vec3 Loft::point(double t, double theta) const { return point(t, theta, false); }

Vec3 Loft::point(double t, double theta, bool centreOnly) const {
  const Section sec = interpolate(shape.sections, t);
  const double k = scale * radiusScale;
  const double centreU = sole ? sec.back * k : sec.cu * scale;
  Vec3 p = start + t * (end - start) + (centreU)*u + (sec.cv * scale) * v;
  if (centreOnly) return p;
  const double f = capFactor(t);
  const double c = std::cos(theta), s = std::sin(theta);
  const double e = 2 / sec.exponent;
  double x = (c >= 0 ? sec.front : sec.back) * signedPow(c, e) * f * k;
  double y = (s >= 0 ? sec.lateral : sec.medial) * signedPow(s, e) * f * k;
  double bump = 0;
  for (const auto& b : shape.bumps) {
    double dTheta = theta - b.thetaDeg * M_PI / 180;
    dTheta = std::remainder(dTheta, 2 * M_PI);
    const double st = b.sigmaT, sa = b.sigmaThetaDeg * M_PI / 180;
    bump += b.amplitude * k * f *
            std::exp(-0.5 * ((t - b.t) * (t - b.t) / (st * st) + dTheta * dTheta / (sa * sa)));
  }
  const double r = std::hypot(x, y);
  if (bump != 0 && r > 0) {
    x += bump * x / r;
    y += bump * y / r;
  }
  return p + x * u + y * v;
}

Vec3 Loft::normal(double t, double theta) const {
  const double dt = 1e-4, da = 1e-4;
  const Vec3 pt = point(std::min(1.0, t + dt), theta) - point(std::max(0.0, t - dt), theta);
  const Vec3 pa = point(t, theta + da) - point(t, theta - da);
  Vec3 n = normalize(cross(pt, pa));
  // Point away from the axis.
  if (dot(n, point(t, theta) - centre(t)) < 0) n = -1.0 * n;
  return n;
}

TriangleMesh Loft::mesh(double t0, double t1) const {
  const bool round0 = t0 <= 0 && shape.cap0 > 0;
  const bool round1 = t1 >= 1 && shape.cap1 > 0;
  const int n = shape.rings, m = shape.around;
  TriangleMesh out;
  // Cluster rings towards rounded ends, where the surface turns fastest.
  auto ringT = [&](int i) {
    const double x = double(i) / n;
    double g = x;
    if (round0 && round1) g = 0.5 * (1 - std::cos(M_PI * x));
    else if (round0) g = 1 - std::cos(0.5 * M_PI * x);
    else if (round1) g = std::sin(0.5 * M_PI * x);
    return t0 + (t1 - t0) * g;
  };
  std::vector<int> ringStart(n + 1, -1);
  int pole0 = -1, pole1 = -1;
  for (int i = 0; i <= n; ++i) {
    const double t = ringT(i);
    if ((i == 0 && round0) || (i == n && round1)) {
      (i == 0 ? pole0 : pole1) = int(out.vertices.size());
      out.vertices.push_back(centre(t));
      continue;
    }
    ringStart[i] = int(out.vertices.size());
    for (int j = 0; j < m; ++j) out.vertices.push_back(point(t, 2 * M_PI * j / m));
  }
  if (!round0) {
    pole0 = int(out.vertices.size());
    out.vertices.push_back(centre(ringT(0)));
  }
  if (!round1) {
    pole1 = int(out.vertices.size());
    out.vertices.push_back(centre(ringT(n)));
  }
  auto at = [&](int i, int j) { return ringStart[i] + (j % m); };
  const int first = round0 ? 1 : 0, last = round1 ? n - 1 : n;
  for (int j = 0; j < m; ++j) out.triangles.push_back({pole0, at(first, j + 1), at(first, j)});
  for (int i = first; i < last; ++i)
    for (int j = 0; j < m; ++j) {
      out.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      out.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (int j = 0; j < m; ++j) out.triangles.push_back({pole1, at(last, j), at(last, j + 1)});
  // The winding above is outward for a right-handed (u, v, axis) frame; flip otherwise.
  if (dot(cross(u, v), end - start) < 0)
    for (auto& tri : out.triangles) std::swap(tri[1], tri[2]);
  return out;
}

}  // namespace athletics::generator
