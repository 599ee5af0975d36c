// The gait analysis on synthetic foot forces whose crossings, steps and means are worked out
// by hand below (pipeline/src/gait.{hpp,cpp}; definitions in docs/gait.md).
#include "gait.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <string>

#include "athletics/errors.hpp"
#include "support/test_files.hpp"

namespace athletics::gait {
namespace {

constexpr double kDt = 0.01;        // s, 101 samples over [0, 1]
constexpr double kThreshold = 20;   // N

// Vertical force of one stance with breakpoints on samples: 0 up to `on`, 40 N one sample
// later, 800 N from two samples after `on` to two before `off`, 40 N one sample before `off`,
// 0 from `off`. The 20 N crossings are then half-way through the first and last intervals:
// touchdown at on + 5 ms, liftoff at off − 5 ms.
double stanceForce(double t, double on, double off) {
  const double e = 1e-9;
  if (t <= on + e || t >= off - e) return 0;
  if (t < on + kDt + e) return 40 * (t - on) / kDt;
  if (t > off - kDt - e) return 40 * (off - t) / kDt;
  if (t < on + 2 * kDt - e) return 40 + 760 * (t - on - kDt) / kDt;
  if (t > off - 2 * kDt + e) return 40 + 760 * (off - kDt - t) / kDt;
  return 800;
}

// Direction of travel u = (0.6, 0.8) and its left normal w: feet land 0.1 m either side of
// the line, so a length that leaked the lateral offset would show.
const double kU[2] = {0.6, 0.8}, kW[2] = {-0.8, 0.6};

void pushPoint(std::vector<double>& channel, double s, double lateral) {
  channel.insert(channel.end(), {s * kU[0] + lateral * kW[0], s * kU[1] + lateral * kW[1], 0.0});
}

// Left stances (on, off): (0.10, 0.32), (0.60, 0.92), (0.94, past the end); right: one under
// way at t = 0 lifting off at 0.05 − 0.005, then (0.40, 0.62). Touchdowns:
//   L1 0.105 (landing point s = 0)   R1 0.405 (s = 1.2)   L2 0.605 (s = 2.0)   L3 0.945 (s = 2.9)
// Each foot's point is its next landing point, switched at mid-swing, so it is constant near
// every touchdown. COM velocity: `speed(t)` along u.
GaitInput synthetic(const std::function<double(double)>& speed) {
  GaitInput input;
  input.forceThreshold = kThreshold;
  for (int i = 0; i <= 100; ++i) {
    const double t = i * kDt;
    input.time.push_back(t);
    const double initialRight = t <= 0.03 + 1e-9 ? 800 : t < 0.04 + 1e-9 ? 800 - 760 * (t - 0.03) / kDt
                                                : t < 0.05 - 1e-9 ? 40 * (0.05 - t) / kDt : 0;
    input.force[kLeft].push_back(stanceForce(t, 0.10, 0.32) + stanceForce(t, 0.60, 0.92) + (t > 0.94 + 1e-9 ? std::min(800.0, 4000 * (t - 0.94)) : 0));
    input.force[kRight].push_back(initialRight + stanceForce(t, 0.40, 0.62));
    pushPoint(input.position[kLeft], t < 0.45 ? 0.0 : t < 0.93 ? 2.0 : 2.9, 0.1);
    pushPoint(input.position[kRight], t < 0.2 ? -0.4 : 1.2, -0.1);
    const double v = speed(t);
    input.comVelocity.insert(input.comVelocity.end(), {v * kU[0], v * kU[1], -0.3});
  }
  return input;
}

TEST(Gait, StancesAtTheInterpolatedCrossings) {
  const GaitAnalysis analysis = analyseGait(synthetic([](double) { return 4.0; }));
  ASSERT_EQ(analysis.stances.size(), 5u);
  // The right stance under way at t = 0 comes first, without a touchdown; 800 → 40 → 0 over
  // 0.03–0.05 crosses 20 N half-way through the last interval.
  EXPECT_EQ(analysis.stances[0].foot, kRight);
  EXPECT_TRUE(std::isnan(analysis.stances[0].touchdown));
  EXPECT_NEAR(analysis.stances[0].liftoff, 0.045, 1e-12);
  const double touchdowns[] = {0.105, 0.405, 0.605, 0.945};
  const int feet[] = {kLeft, kRight, kLeft, kLeft};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(analysis.stances[size_t(k) + 1].foot, feet[k]) << k;
    EXPECT_NEAR(analysis.stances[size_t(k) + 1].touchdown, touchdowns[k], 1e-12) << k;
  }
  EXPECT_NEAR(analysis.stances[1].liftoff, 0.315, 1e-12);
  EXPECT_NEAR(analysis.stances[2].liftoff, 0.615, 1e-12);
  EXPECT_NEAR(analysis.stances[3].liftoff, 0.915, 1e-12);
  // The last stance is still loaded at the last sample: no liftoff.
  EXPECT_TRUE(std::isnan(analysis.stances[4].liftoff));
  // L3's ramp 0 → 40 N over 0.94–0.95 crosses 20 N at 0.945; its point is the landing point.
  EXPECT_NEAR(analysis.stances[4].touchdownPoint[0], 2.9 * kU[0] + 0.1 * kW[0], 1e-12);
}

TEST(Gait, StepsByHand) {
  const GaitAnalysis analysis = analyseGait(synthetic([](double) { return 4.0; }));
  // L1 → R1 and R1 → L2 are steps; L2 → L3 lands the same foot twice: no step.
  ASSERT_EQ(analysis.steps.size(), 2u);
  ASSERT_EQ(analysis.unpairedTouchdowns.size(), 1u);
  EXPECT_NEAR(analysis.unpairedTouchdowns[0], 0.605, 1e-12);

  const Step& first = analysis.steps[0];
  EXPECT_EQ(first.foot, kLeft);
  EXPECT_NEAR(first.stance, 0.315 - 0.105, 1e-12);
  EXPECT_NEAR(first.flight, 0.405 - 0.315, 1e-12);  // 90 ms in the air
  EXPECT_NEAR(first.duration, 0.3, 1e-12);
  EXPECT_NEAR(first.frequency, 1 / 0.3, 1e-9);
  EXPECT_NEAR(first.length, 1.2, 1e-12);           // along u; the ±0.1 m lateral offsets drop out
  EXPECT_NEAR(first.strideLength, 2.0, 1e-12);     // L1 → L2
  EXPECT_NEAR(first.speed, 4.0, 1e-12);            // |v| along u, the vertical part ignored
  EXPECT_NEAR(first.width, 0.2, 1e-12);            // left foot 0.1 m left of the line, right 0.1 m right

  const Step& second = analysis.steps[1];
  EXPECT_EQ(second.foot, kRight);
  EXPECT_NEAR(second.stance, 0.615 - 0.405, 1e-12);
  EXPECT_NEAR(second.flight, 0.605 - 0.615, 1e-12);  // −10 ms: double support
  EXPECT_NEAR(second.duration, 0.2, 1e-12);
  EXPECT_NEAR(second.length, 0.8, 1e-12);
  EXPECT_TRUE(std::isnan(second.strideLength));      // the next right touchdown never comes
  EXPECT_NEAR(second.width, 0.2, 1e-12);             // the same whichever foot lands first
}

TEST(Gait, SummaryMeansAndDeviationsByHand) {
  const GaitInput input = synthetic([](double) { return 4.0; });
  const GaitAnalysis analysis = analyseGait(input);
  const Summary all = summariseGait(analysis, input, 0, 1);
  EXPECT_EQ(all.steps, 2);
  EXPECT_EQ(all.doubleSupportSteps, 1);
  EXPECT_EQ(all.unpairedTouchdowns, 1);
  EXPECT_NEAR(all.stance.mean, 0.21, 1e-12);
  EXPECT_NEAR(all.stance.sd, 0, 1e-12);
  // flight 0.09 and −0.01: mean 0.04, sd sqrt((0.05² + 0.05²) / 1)
  EXPECT_NEAR(all.flight.mean, 0.04, 1e-12);
  EXPECT_NEAR(all.flight.sd, 0.05 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(all.length.mean, 1.0, 1e-12);
  EXPECT_NEAR(all.length.sd, 0.2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(all.width.mean, 0.2, 1e-12);
  // 1/0.3 and 1/0.2 steps/s
  EXPECT_NEAR(all.frequency.mean, (10.0 / 3 + 5) / 2, 1e-9);
  EXPECT_NEAR(all.frequency.sd, (5 - 10.0 / 3) / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(all.strideLength.count, 1);
  EXPECT_NEAR(all.strideLength.mean, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(all.strideLength.sd));
  EXPECT_NEAR(all.speed.mean, 4.0, 1e-12);
  EXPECT_NEAR(all.comSpeed, 4.0, 1e-12);

  // From 0.2 s only R1 → L2 is inside; L1 → L2's stride is not (it starts at 0.105).
  const Summary late = summariseGait(analysis, input, 0.2, 1);
  EXPECT_EQ(late.steps, 1);
  EXPECT_NEAR(late.duration.mean, 0.2, 1e-12);
  EXPECT_EQ(late.strideLength.count, 0);
  // Up to 0.5 s: L1 → R1 is inside, but its stride ends at 0.605, outside.
  const Summary early = summariseGait(analysis, input, 0, 0.5);
  EXPECT_EQ(early.steps, 1);
  EXPECT_EQ(early.doubleSupportSteps, 0);
  EXPECT_EQ(early.strideLength.count, 0);
  EXPECT_EQ(early.unpairedTouchdowns, 0);
}

TEST(Gait, CrossoverStepsHaveANegativeWidth) {
  // The same run mirrored across the line of travel: the left foot lands 0.1 m right of it
  // and the right foot 0.1 m left of it, each crossing over the other.
  GaitInput input = synthetic([](double) { return 4.0; });
  for (auto& channel : input.position)
    for (size_t i = 0; i < channel.size(); i += 3) {
      const double lateral = channel[i] * kW[0] + channel[i + 1] * kW[1];
      channel[i] -= 2 * lateral * kW[0];
      channel[i + 1] -= 2 * lateral * kW[1];
    }
  const GaitAnalysis analysis = analyseGait(input);
  ASSERT_EQ(analysis.steps.size(), 2u);
  EXPECT_NEAR(analysis.steps[0].width, -0.2, 1e-12);
  EXPECT_NEAR(analysis.steps[1].width, -0.2, 1e-12);
  EXPECT_NEAR(analysis.steps[0].length, 1.2, 1e-12);  // lengths unchanged by the mirror
}

TEST(Gait, StepSpeedIsTheTimeMeanOverTheStep) {
  // v = 3 + 2t along u: the exact mean over [a, b] is 3 + (a + b), whatever the sampling.
  const GaitAnalysis analysis = analyseGait(synthetic([](double t) { return 3 + 2 * t; }));
  ASSERT_EQ(analysis.steps.size(), 2u);
  EXPECT_NEAR(analysis.steps[0].speed, 3 + (0.105 + 0.405), 1e-12);
  EXPECT_NEAR(analysis.steps[1].speed, 3 + (0.405 + 0.605), 1e-12);
  EXPECT_NEAR(analysis.steps[0].length, 1.2, 1e-12);  // the direction, not the speed, matters
}

TEST(Gait, CrossingFractionFollowsTheForce) {
  GaitInput input;
  input.forceThreshold = 20;
  const double left[] = {0, 10, 50, 100, 30, 0}, right[] = {0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 6; ++i) {
    input.time.push_back(0.1 * i);
    input.force[kLeft].push_back(left[i]);
    input.force[kRight].push_back(right[i]);
    pushPoint(input.position[kLeft], i, 0);   // the foot moves 1 m a sample along u
    pushPoint(input.position[kRight], 0, 0);
    input.comVelocity.insert(input.comVelocity.end(), {0, 0, 0});
  }
  const GaitAnalysis analysis = analyseGait(input);
  ASSERT_EQ(analysis.stances.size(), 1u);
  EXPECT_NEAR(analysis.stances[0].touchdown, 0.1 + 0.1 * (20 - 10) / (50 - 10.0), 1e-12);  // 0.125
  EXPECT_NEAR(analysis.stances[0].liftoff, 0.4 + 0.1 * (20 - 30) / (0 - 30.0), 1e-12);    // 0.4333
  // The point is interpolated at the same fraction: 1.25 m along u.
  EXPECT_NEAR(analysis.stances[0].touchdownPoint[0], 1.25 * kU[0], 1e-12);
  EXPECT_TRUE(analysis.steps.empty());
}

TEST(Gait, MismatchedArraysAreRejected) {
  GaitInput input = synthetic([](double) { return 4.0; });
  input.force[kRight].pop_back();
  EXPECT_THROW(analyseGait(input), std::invalid_argument);
}

TEST(GaitReference, TheShippedTableCitesEveryNumber) {
  const ReferenceTable table = readReferenceTable(std::string(ATHLETICS_SOURCE_DIR) + "/assets/reference/human_running.yaml");
  ASSERT_FALSE(table.rows.empty());
  ASSERT_FALSE(table.sources.empty());
  for (const auto& [key, citation] : table.sources) EXPECT_GT(citation.size(), 20u) << key;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    if (r) {
      EXPECT_GT(table.rows[r].speed, table.rows[r - 1].speed);
    }
    for (const ReferenceValue& value : table.rows[r].values) {
      EXPECT_GT(value.value, 0) << table.rows[r].speed << " " << value.quantity;
      EXPECT_FALSE(value.source.empty());
    }
  }
}

TEST(GaitReference, AnUncitedOrUnknownEntryIsAnError) {
  const std::string dir = test_files::freshTempDir("gait_test");
  const std::string path = dir + "/table.yaml";
  test_files::writeBytes(path, "sources:\n  a: \"Someone (2000). A title. A journal 1, 1-2.\"\nspeeds:\n"
                               "  - speed: 4\n    stance: {value: 0.2}\n");
  try {
    readReferenceTable(path);
    FAIL() << "a value without a source was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().line, 5);
    EXPECT_NE(std::string(error.what()).find("source"), std::string::npos) << error.what();
  }
  test_files::writeBytes(path, "sources:\n  a: \"Someone (2000). A title. A journal 1, 1-2.\"\nspeeds:\n"
                               "  - speed: 4\n    cadence: {value: 3, source: a}\n");
  EXPECT_THROW(readReferenceTable(path), InputError);
  test_files::writeBytes(path, "sources:\n  a: \"Someone (2000). A title. A journal 1, 1-2.\"\nspeeds:\n"
                               "  - speed: 4\n    stance: {value: 0.2, source: b}\n");
  EXPECT_THROW(readReferenceTable(path), InputError);
  EXPECT_THROW(readReferenceTable(dir + "/missing.yaml"), InputError);
}

}  // namespace
}  // namespace athletics::gait
