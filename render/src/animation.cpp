#include "animation.hpp"

#include <algorithm>
#include <cmath>

#include "athletics/errors.hpp"

namespace athletics::render {

SampleSpan locate(const std::vector<double>& time, double t) {
  SampleSpan span;
  if (time.size() < 2 || t <= time.front()) return span;
  if (t >= time.back()) {
    span.i0 = span.i1 = time.size() - 1;
    return span;
  }
  const size_t i1 = size_t(std::upper_bound(time.begin(), time.end(), t) - time.begin());
  span.i0 = i1 - 1;
  span.i1 = i1;
  const double dt = time[i1] - time[i1 - 1];
  span.s = dt > 0 ? (t - time[i1 - 1]) / dt : 0;
  return span;
}

D3 interpolateVec3(const std::vector<double>& channel, const SampleSpan& span) {
  D3 v{};
  for (int k = 0; k < 3; ++k) v[k] = (1 - span.s) * channel[3 * span.i0 + k] + span.s * channel[3 * span.i1 + k];
  return v;
}

Rigid bodyPose(const BodyTrack& body, const SampleSpan& span) {
  auto quat = [&](size_t i) {
    const double* q = &body.orientation[4 * i];
    return Quat{q[0], q[1], q[2], q[3]};
  };
  Rigid pose;
  pose.rotation = slerp(quat(span.i0), quat(span.i1), span.s);
  pose.translation = interpolateVec3(body.position, span);
  return pose;
}

void validateRecording(const SimRecording& recording, const std::string& cachePath) {
  auto fail = [&](const std::string& what) { throw InputError(SourceLocation{cachePath, 0, 0}, "", what); };
  const size_t n = recording.time.size();
  if (n == 0) fail("the sim cache holds no samples: re-run the sim stage");
  for (size_t i = 1; i < n; ++i)
    if (!(recording.time[i] > recording.time[i - 1])) fail("sample times are not increasing at sample " + std::to_string(i));
  for (const ActorTrack& actor : recording.actors) {
    if (actor.com.size() != 3 * n) fail("actors/" + actor.name + "/com has the wrong number of samples");
    for (const BodyTrack& body : actor.bodies) {
      const std::string where = "actors/" + actor.name + "/bodies/" + body.name;
      if (body.position.size() != 3 * n || body.orientation.size() != 4 * n)
        fail(where + ": position/orientation have the wrong number of samples");
      for (size_t i = 0; i < n; ++i) {
        const double* p = &body.position[3 * i];
        const double* q = &body.orientation[4 * i];
        bool finite = true;
        for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(p[k]);
        for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(q[k]);
        char time[32];
        std::snprintf(time, sizeof time, "%.4f", recording.time[i]);
        if (!finite) fail(where + ": non-finite transform at t = " + time + " s (the simulation blew up): re-run the sim stage");
        const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        if (std::abs(norm - 1) > 1e-3) fail(where + ": orientation is not a unit quaternion at t = " + time + " s");
      }
    }
  }
}

}  // namespace athletics::render
