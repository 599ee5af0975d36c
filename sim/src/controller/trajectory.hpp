// Smooth desired trajectories: the paper moves servo set points smoothly rather than
// stepping them, which keeps joint torques continuous.
#pragma once

#include <algorithm>

namespace athletics::sim {

// A quintic blend from `from` to `to` over [start, start + duration]: zero velocity and
// acceleration at both ends.
struct SmoothTransition {
  double start = 0, duration = 0;
  double from = 0, to = 0;

  double progress(double t) const {
    if (duration <= 0) return t >= start ? 1.0 : 0.0;
    return std::clamp((t - start) / duration, 0.0, 1.0);
  }
  double value(double t) const {
    const double s = progress(t);
    return from + (to - from) * s * s * s * (10 - 15 * s + 6 * s * s);
  }
  double rate(double t) const {
    if (duration <= 0 || t <= start || t >= start + duration) return 0;
    const double s = progress(t);
    return (to - from) * 30 * s * s * (1 - s) * (1 - s) / duration;
  }
};

}  // namespace athletics::sim
