#include "camera.hpp"

#include <algorithm>
#include <cmath>

#include "animation.hpp"
#include "athletics/errors.hpp"

namespace athletics::render {

D3 catmullRom(const std::vector<D3>& points, double u) {
  const int segments = int(points.size()) - 1;
  if (segments <= 0) return points.empty() ? D3{} : points[0];
  const double x = std::clamp(u, 0.0, 1.0) * segments;
  const int i = std::min(int(x), segments - 1);
  const double s = x - i;
  auto point = [&](int k) { return points[std::clamp(k, 0, segments)]; };
  const D3 p0 = point(i - 1), p1 = point(i), p2 = point(i + 1), p3 = point(i + 2);
  D3 r{};
  for (int k = 0; k < 3; ++k)
    r[k] = 0.5 * (2 * p1[k] + (-p0[k] + p2[k]) * s + (2 * p0[k] - 5 * p1[k] + 4 * p2[k] - p3[k]) * s * s +
                  (-p0[k] + 3 * p1[k] - 3 * p2[k] + p3[k]) * s * s * s);
  return r;
}

std::vector<double> smoothTrack(const std::vector<double>& time, const std::vector<double>& track, double tau) {
  std::vector<double> out(track.size());
  if (time.empty()) return out;
  for (int k = 0; k < 3; ++k) out[k] = track[k];
  for (size_t i = 1; i < time.size(); ++i) {
    const double h = time[i] - time[i - 1];
    for (int k = 0; k < 3; ++k) {
      const double x0 = track[3 * (i - 1) + k], x1 = track[3 * i + k], f0 = out[3 * (i - 1) + k];
      if (tau <= 0) {
        out[3 * i + k] = x1;
        continue;
      }
      // f = x − τv is the particular solution for x moving at v; the rest decays as e^(−h/τ).
      const double v = (x1 - x0) / h, decay = std::exp(-h / tau);
      out[3 * i + k] = x1 - tau * v + (f0 - x0 + tau * v) * decay;
    }
  }
  return out;
}

CameraPath::CameraPath(const Shot& shot, const SimRecording& recording, const std::string& cachePath)
    : camera_(shot.camera), duration_(shot.duration()), time_(recording.time) {
  if (camera_.type != "tracking") return;
  for (const ActorTrack& actor : recording.actors)
    if (actor.name == camera_.actor) com_ = actor.com;
  if (com_.empty())
    throw InputError(SourceLocation{cachePath, 0, 0}, "",
                     "the tracking camera follows actor '" + camera_.actor + "', who is not in the sim cache");
  smoothed_ = smoothTrack(time_, com_, camera_.smoothing);
}

CameraPose CameraPath::at(double t) const {
  CameraPose pose;
  pose.fovRad = camera_.fovDeg * M_PI / 180;
  pose.aperture = camera_.aperture;
  pose.focusDistance = camera_.focusDistance;
  if (camera_.type == "tracking") {
    // Between samples, continue the filter from the previous sample for the partial step.
    const SampleSpan span = locate(time_, t);
    const double h = span.s * (span.i1 > span.i0 ? time_[span.i1] - time_[span.i0] : 0);
    const D3 x = interpolateVec3(com_, span);
    for (int k = 0; k < 3; ++k) {
      const double x0 = com_[3 * span.i0 + k], f0 = smoothed_[3 * span.i0 + k];
      double f = x[k];
      if (camera_.smoothing > 0 && h > 0) {
        const double v = (x[k] - x0) / h, decay = std::exp(-h / camera_.smoothing);
        f = x[k] - camera_.smoothing * v + (f0 - x0 + camera_.smoothing * v) * decay;
      } else if (camera_.smoothing > 0) {
        f = f0;
      }
      pose.target[k] = f;
      pose.position[k] = f + camera_.offset[k];
    }
  } else if (camera_.type == "dolly") {
    pose.position = catmullRom(camera_.path, duration_ > 0 ? t / duration_ : 0);
    pose.target = camera_.target;
  } else {
    pose.position = camera_.position;
    pose.target = camera_.target;
  }
  return pose;
}

Lens::Lens(const CameraPose& pose, int width, int height) {
  position_ = toV3(pose.position);
  const V3 toTarget = toV3(pose.target) - position_;
  forward_ = normalize(toTarget);
  // Z is up; looking straight up or down, fall back to +Y as the image's up.
  const V3 worldUp = std::abs(forward_.z) > 0.999f ? V3{0, 1, 0} : V3{0, 0, 1};
  right_ = normalize(cross(forward_, worldUp));
  up_ = cross(right_, forward_);
  tanHalf_ = float(std::tan(pose.fovRad / 2));
  width_ = float(width);
  height_ = float(height);
  aspect_ = width_ / height_;
  pixelX_ = 2 * tanHalf_ * aspect_ / width_;
  pixelY_ = 2 * tanHalf_ / height_;
  lensRadius_ = float(pose.aperture / 2);
  focus_ = pose.focusDistance > 0 ? float(pose.focusDistance) : std::max(1e-3f, dot(toTarget, forward_));
}

void Lens::ray(float px, float py, float lu, float lv, V3& origin, V3& direction) const {
  const float sx = px * pixelX_ - tanHalf_ * aspect_;
  const float sy = tanHalf_ - py * pixelY_;
  const V3 d = forward_ + right_ * sx + up_ * sy;  // reaches the plane one metre ahead
  if (lensRadius_ <= 0) {
    origin = position_;
    direction = normalize(d);
    return;
  }
  // Thin lens: every ray through the pixel meets at the focus plane; concentric disk mapping
  // (Shirley–Chiu) keeps the lens samples stratified.
  const float a = 2 * lu - 1, b = 2 * lv - 1;
  float r = 0, phi = 0;
  if (a != 0 || b != 0) {
    if (std::abs(a) > std::abs(b)) {
      r = a;
      phi = float(M_PI / 4) * (b / a);
    } else {
      r = b;
      phi = float(M_PI / 2) - float(M_PI / 4) * (a / b);
    }
  }
  const V3 offset = (right_ * std::cos(phi) + up_ * std::sin(phi)) * (r * lensRadius_);
  const V3 focusPoint = position_ + d * focus_;
  origin = position_ + offset;
  direction = normalize(focusPoint - origin);
}

}  // namespace athletics::render
