#include "gait.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>

#include "athletics/errors.hpp"

namespace athletics::gait {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Vec2 = std::array<double, 2>;

// The time at which the linear interpolation between samples i-1 and i crosses `threshold`,
// and the fraction of the interval it lies at.
double crossingFraction(const std::vector<double>& force, size_t i, double threshold) {
  const double a = force[i - 1], b = force[i];
  return b == a ? 1.0 : std::clamp((threshold - a) / (b - a), 0.0, 1.0);
}

Vec2 horizontalAt(const std::vector<double>& position, size_t i, double fraction) {
  Vec2 point;
  for (int k = 0; k < 2; ++k)
    point[k] = position[3 * (i - 1) + k] + fraction * (position[3 * i + k] - position[3 * (i - 1) + k]);
  return point;
}

// Horizontal COM velocity at time t, linearly interpolated (clamped to the recording).
Vec2 velocityAt(const GaitInput& input, double t) {
  const std::vector<double>& time = input.time;
  const size_t upper = size_t(std::lower_bound(time.begin(), time.end(), t) - time.begin());
  if (upper == 0) return {input.comVelocity[0], input.comVelocity[1]};
  if (upper >= time.size()) return {input.comVelocity[3 * (time.size() - 1)], input.comVelocity[3 * (time.size() - 1) + 1]};
  const double f = (t - time[upper - 1]) / (time[upper] - time[upper - 1]);
  Vec2 v;
  for (int k = 0; k < 2; ++k)
    v[k] = input.comVelocity[3 * (upper - 1) + k] + f * (input.comVelocity[3 * upper + k] - input.comVelocity[3 * (upper - 1) + k]);
  return v;
}

// Time average over [a, b] of the piecewise-linear horizontal COM velocity (trapezoids, with
// the partial intervals at both ends), so a step's mean does not depend on where the samples fall.
Vec2 meanVelocity(const GaitInput& input, double a, double b) {
  if (!(b > a)) return velocityAt(input, a);
  std::vector<double> knots{a};
  for (double t : input.time)
    if (t > a && t < b) knots.push_back(t);
  knots.push_back(b);
  Vec2 sum{0, 0};
  Vec2 previous = velocityAt(input, a);
  for (size_t j = 1; j < knots.size(); ++j) {
    const Vec2 current = velocityAt(input, knots[j]);
    for (int k = 0; k < 2; ++k) sum[k] += 0.5 * (previous[k] + current[k]) * (knots[j] - knots[j - 1]);
    previous = current;
  }
  return {sum[0] / (b - a), sum[1] / (b - a)};
}

double norm(const Vec2& v) { return std::hypot(v[0], v[1]); }

// The unit direction of travel over [a, b]: the mean horizontal COM velocity's; where the body
// barely moves, the displacement between the touchdown points'; else +X.
Vec2 travelDirection(const Vec2& meanV, const Vec2& from, const Vec2& to) {
  if (norm(meanV) > 1e-9) return {meanV[0] / norm(meanV), meanV[1] / norm(meanV)};
  const Vec2 d{to[0] - from[0], to[1] - from[1]};
  if (norm(d) > 1e-12) return {d[0] / norm(d), d[1] / norm(d)};
  return {1, 0};
}

double along(const Vec2& from, const Vec2& to, const Vec2& direction) {
  return (to[0] - from[0]) * direction[0] + (to[1] - from[1]) * direction[1];
}

std::vector<Stance> footStances(const GaitInput& input, int foot) {
  const std::vector<double>& force = input.force[size_t(foot)];
  const std::vector<double>& position = input.position[size_t(foot)];
  const std::vector<double>& time = input.time;
  std::vector<Stance> stances;
  if (time.empty()) return stances;
  bool loaded = force[0] > input.forceThreshold;
  if (loaded) stances.push_back({foot, kNaN, kNaN, {kNaN, kNaN}});
  for (size_t i = 1; i < time.size(); ++i) {
    const bool now = force[i] > input.forceThreshold;
    if (now == loaded) continue;
    const double f = crossingFraction(force, i, input.forceThreshold);
    const double t = time[i - 1] + f * (time[i] - time[i - 1]);
    if (now) stances.push_back({foot, t, kNaN, horizontalAt(position, i, f)});
    else stances.back().liftoff = t;
    loaded = now;
  }
  return stances;
}

}  // namespace

const char* footName(int foot) { return foot == kLeft ? "left" : "right"; }

Statistic statistic(const std::vector<double>& values) {
  Statistic s;
  double sum = 0;
  for (double v : values)
    if (std::isfinite(v)) ++s.count, sum += v;
  if (s.count == 0) return {0, kNaN, kNaN};
  s.mean = sum / s.count;
  double squares = 0;
  for (double v : values)
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  s.sd = s.count > 1 ? std::sqrt(squares / (s.count - 1)) : kNaN;
  return s;
}

GaitAnalysis analyseGait(const GaitInput& input) {
  const size_t n = input.time.size();
  for (int foot = 0; foot < 2; ++foot)
    if (input.force[size_t(foot)].size() != n || input.position[size_t(foot)].size() != 3 * n)
      throw std::invalid_argument(std::string("gait: the ") + footName(foot) + " foot's arrays do not match the time samples");
  if (input.comVelocity.size() != 3 * n) throw std::invalid_argument("gait: the COM velocity does not match the time samples");

  GaitAnalysis analysis;
  for (int foot = 0; foot < 2; ++foot)
    for (const Stance& stance : footStances(input, foot)) analysis.stances.push_back(stance);
  // A stance without a touchdown (under way at the first sample) sorts first.
  std::stable_sort(analysis.stances.begin(), analysis.stances.end(), [](const Stance& a, const Stance& b) {
    const double ta = std::isnan(a.touchdown) ? -std::numeric_limits<double>::infinity() : a.touchdown;
    const double tb = std::isnan(b.touchdown) ? -std::numeric_limits<double>::infinity() : b.touchdown;
    return ta < tb;
  });

  std::vector<const Stance*> landed;
  for (const Stance& stance : analysis.stances)
    if (!std::isnan(stance.touchdown)) landed.push_back(&stance);
  std::vector<int> stepStart;  // index into `landed` of each step's first touchdown
  for (size_t k = 0; k + 1 < landed.size(); ++k) {
    const Stance& a = *landed[k];
    const Stance& b = *landed[k + 1];
    if (b.foot == a.foot) {
      analysis.unpairedTouchdowns.push_back(a.touchdown);
      continue;
    }
    Step step;
    step.foot = a.foot;
    step.touchdown = a.touchdown;
    step.liftoff = a.liftoff;
    step.nextTouchdown = b.touchdown;
    step.stance = a.liftoff - a.touchdown;
    step.flight = b.touchdown - a.liftoff;
    step.duration = b.touchdown - a.touchdown;
    step.frequency = 1 / step.duration;
    const Vec2 v = meanVelocity(input, a.touchdown, b.touchdown);
    const Vec2 direction = travelDirection(v, a.touchdownPoint, b.touchdownPoint);
    step.length = along(a.touchdownPoint, b.touchdownPoint, direction);
    const Vec2& left = a.foot == kLeft ? a.touchdownPoint : b.touchdownPoint;
    const Vec2& right = a.foot == kLeft ? b.touchdownPoint : a.touchdownPoint;
    step.width = along(right, left, {-direction[1], direction[0]});  // along the left normal of travel
    step.speed = v[0] * direction[0] + v[1] * direction[1];
    step.strideLength = kNaN;
    if (k + 2 < landed.size() && landed[k + 2]->foot == a.foot) {
      const Stance& c = *landed[k + 2];
      const Vec2 strideV = meanVelocity(input, a.touchdown, c.touchdown);
      step.strideLength = along(a.touchdownPoint, c.touchdownPoint, travelDirection(strideV, a.touchdownPoint, c.touchdownPoint));
    }
    analysis.steps.push_back(step);
  }
  return analysis;
}

Summary summariseGait(const GaitAnalysis& analysis, const GaitInput& input, double from, double to) {
  Summary summary;
  summary.from = from;
  summary.to = to;
  std::vector<double> stance, flight, duration, frequency, length, stride, width, speed;
  for (const Step& step : analysis.steps) {
    if (step.touchdown < from || step.nextTouchdown > to) continue;
    ++summary.steps;
    const bool liftoffInside = std::isfinite(step.liftoff) && step.liftoff <= to;
    stance.push_back(liftoffInside ? step.stance : kNaN);
    flight.push_back(liftoffInside ? step.flight : kNaN);
    if (liftoffInside && step.flight < 0) ++summary.doubleSupportSteps;
    duration.push_back(step.duration);
    frequency.push_back(step.frequency);
    length.push_back(step.length);
    width.push_back(step.width);
    speed.push_back(step.speed);
    // A stride ends two touchdowns later; it counts only if that one is inside too.
    const auto next = std::find_if(analysis.steps.begin(), analysis.steps.end(),
                                   [&](const Step& s) { return s.touchdown == step.nextTouchdown; });
    stride.push_back(next != analysis.steps.end() && next->nextTouchdown <= to ? step.strideLength : kNaN);
  }
  for (double t : analysis.unpairedTouchdowns) summary.unpairedTouchdowns += t >= from && t <= to;
  summary.stance = statistic(stance);
  summary.flight = statistic(flight);
  summary.duration = statistic(duration);
  summary.frequency = statistic(frequency);
  summary.length = statistic(length);
  summary.strideLength = statistic(stride);
  summary.width = statistic(width);
  summary.speed = statistic(speed);
  double sum = 0;
  int count = 0;
  for (size_t i = 0; i < input.time.size(); ++i)
    if (input.time[i] >= from && input.time[i] <= to) {
      sum += std::hypot(input.comVelocity[3 * i], input.comVelocity[3 * i + 1]);
      ++count;
    }
  summary.comSpeed = count ? sum / count : kNaN;
  return summary;
}

// --- the published reference table ---------------------------------------------------------

namespace {

SourceLocation where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return {file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

const std::set<std::string> kQuantities{"stance", "flight", "step_frequency", "step_length", "step_width"};

std::string quantityList() {  // "flight, stance, ...": the error message names what kQuantities allows
  std::string list;
  for (const std::string& q : kQuantities) list += (list.empty() ? "" : ", ") + q;
  return list;
}

}  // namespace

ReferenceTable readReferenceTable(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw InputError({path, 0, 0}, "", "the reference table does not exist (it ships as assets/reference/human_running.yaml)");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& error) {
    throw InputError({path, error.mark.line + 1, error.mark.column + 1}, "", error.msg);
  }
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != "sources" && key != "speeds")
      throw InputError(where(path, entry.first), key, "unknown key; the table has `sources` and `speeds`");
  }
  ReferenceTable table;
  if (!root["sources"].IsMap()) throw InputError({path, 1, 1}, "sources", "needs a map of source key: citation");
  for (const auto& source : root["sources"]) {
    const std::string citation = source.second.IsScalar() ? source.second.as<std::string>() : "";
    if (citation.empty())
      throw InputError(where(path, source.first), "sources." + source.first.as<std::string>(), "needs a citation");
    table.sources.emplace_back(source.first.as<std::string>(), citation);
  }
  auto known = [&](const std::string& key) {
    return std::any_of(table.sources.begin(), table.sources.end(), [&](const auto& s) { return s.first == key; });
  };
  if (!root["speeds"].IsSequence()) throw InputError({path, 1, 1}, "speeds", "needs a list of rows");
  for (size_t r = 0; r < root["speeds"].size(); ++r) {
    const YAML::Node row = root["speeds"][r];
    const std::string rowPath = "speeds[" + std::to_string(r) + "]";
    if (!row["speed"]) throw InputError(where(path, row), rowPath + ".speed", "needs a speed (m/s)");
    ReferenceRow out;
    out.speed = row["speed"].as<double>();
    for (const auto& entry : row) {
      const std::string key = entry.first.as<std::string>();
      if (key == "speed") continue;
      const std::string keyPath = rowPath + "." + key;
      if (!kQuantities.count(key))
        throw InputError(where(path, entry.first), keyPath, "unknown quantity; one of " + quantityList());
      const YAML::Node value = entry.second;
      if (!value["value"] || !value["source"])
        throw InputError(where(path, value), keyPath, "needs `value` and `source` (every number cites where it is from)");
      for (const auto& field : value) {
        const std::string name = field.first.as<std::string>();
        if (name != "value" && name != "source" && name != "note")
          throw InputError(where(path, field.first), keyPath + "." + name, "unknown key; value, source, note");
      }
      const std::string source = value["source"].as<std::string>();
      if (!known(source))
        throw InputError(where(path, value["source"]), keyPath + ".source", "'" + source + "' is not listed under sources");
      out.values.push_back({key, value["value"].as<double>(), source, value["note"] ? value["note"].as<std::string>() : ""});
    }
    table.rows.push_back(out);
  }
  std::sort(table.rows.begin(), table.rows.end(), [](const ReferenceRow& a, const ReferenceRow& b) { return a.speed < b.speed; });
  return table;
}

}  // namespace athletics::gait
