// sim/src/run/run_controller.cpp: what works today. Equations 2–3 against a hand computation,
// the data file, and the Figure 3 state machine on a short run (touchdown, heel-and-toe, toe
// contact, unloading, liftoff and the leg swap). The acceptance tests (20 s at each speed)
// are run_speed_long_test.cpp.
#include "run/run_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "athletics/sim.hpp"
#include "run_test_shot.hpp"

namespace athletics::sim {
namespace {

TEST(RunFootPlacement, MatchesEquations2And3ByHand) {
  // t_s = 0.2 s, ẋ = 4, ẏ = 0.1, ẋd = 4.5, ẏd = 0, θ = 0, l_f = 0.15 m, k = 0.06 s:
  // x_hh = ½(0.2·4 − 0.15) + 0.06(4 − 4.5) = 0.325 − 0.03 = 0.295
  // y_hh = ½(0.2·0.1 − 0) + 0.06(0.1 − 0) = 0.01 + 0.006 = 0.016
  const Vec2 hh = footPlacement(0.2, Vec2(4, 0.1), Vec2(4.5, 0), 0, 0.15, 0.06);
  EXPECT_NEAR(hh[0], 0.295, 1e-12);
  EXPECT_NEAR(hh[1], 0.016, 1e-12);
  // Facing +Y (θ = 90°): the heel-to-ball shift moves to y.
  const Vec2 turned = footPlacement(0.2, Vec2(0, 4), Vec2(0, 4), M_PI / 2, 0.15, 0.06);
  EXPECT_NEAR(turned[0], 0, 1e-12);
  EXPECT_NEAR(turned[1], 0.5 * (0.8 - 0.15), 1e-12);
}

TEST(RunPathSteering, HeadsForThePathPointTheLookaheadAhead) {
  // On the path: its own heading. 1 m to its left with a 3 m lookahead: atan(1/3) to the right.
  EXPECT_NEAR(pathSteeringHeading(0.5, 0.0, 3.0), 0.5, 1e-12);
  EXPECT_NEAR(pathSteeringHeading(0.5, 1.0, 3.0), 0.5 - std::atan(1.0 / 3.0), 1e-12);
  EXPECT_NEAR(pathSteeringHeading(0.5, -1.0, 3.0), 0.5 + std::atan(1.0 / 3.0), 1e-12);
}

TEST(RunPathSteering, SplitsTheCorrectionBetweenHeadingAndVelocity) {
  // By the heading (0): the paper's steering, the desired velocity along the heading.
  const PathSteering byHeading = pathSteering(0.5, 1.0, 3.0, 0.0);
  EXPECT_NEAR(byHeading.heading, pathSteeringHeading(0.5, 1.0, 3.0), 1e-12);
  EXPECT_NEAR(byHeading.velocityAngle, 0.0, 1e-12);
  // By the velocity (1): the body faces along the path; the velocity turns towards it (right).
  const PathSteering byVelocity = pathSteering(0.5, 1.0, 3.0, 1.0);
  EXPECT_NEAR(byVelocity.heading, 0.5, 1e-12);
  EXPECT_NEAR(byVelocity.velocityAngle, -std::atan(1.0 / 3.0), 1e-12);
  // Half and half: the world direction of the desired velocity is the same for small errors.
  const PathSteering half = pathSteering(0.5, 0.1, 3.0, 0.5);
  EXPECT_NEAR(half.heading + half.velocityAngle, pathSteeringHeading(0.5, 0.1, 3.0), 1e-4);
}

TEST(RunCurvePlacement, PutsTheHeelOutwardOfTheCurve) {
  // A left curve (κ > 0) of radius 6 m at 4 m/s: outward is to the right (< 0), 0.1 × 16 / 6 m.
  EXPECT_NEAR(curvePlacement(0.1, 4.0, 1.0 / 6), -0.1 * 16 / 6, 1e-12);
  EXPECT_NEAR(curvePlacement(0.1, 4.0, -1.0 / 6), 0.1 * 16 / 6, 1e-12);  // right curve: to the left
  EXPECT_EQ(curvePlacement(0.1, 4.0, 0.0), 0.0);                          // straight: nothing
}

TEST(RunCurvePlacement, BoundsTheHeelsOutwardOffset) {
  // Floor 0.03 s² at 4 m/s on r 6 m: 0.03 × 16 / 6 = 0.08 m, for a left or a right curve.
  EXPECT_NEAR(boundedCurveOffset(0.015, 0.03, 4.0, 1.0 / 6, 0.0), 0.08, 1e-12);
  EXPECT_NEAR(boundedCurveOffset(-0.02, 0.03, 4.0, -1.0 / 6, 0.0), 0.08, 1e-12);
  EXPECT_EQ(boundedCurveOffset(0.2, 0.03, 4.0, 1.0 / 6, 0.0), 0.2);   // already outward enough
  EXPECT_EQ(boundedCurveOffset(0.4, 0.0, 4.0, 1.0 / 6, 0.3), 0.3);    // the ceiling alone
  EXPECT_EQ(boundedCurveOffset(0.01, 0.0, 4.0, 1.0 / 6, 0.0), 0.01);  // neither: unchanged
  EXPECT_EQ(boundedCurveOffset(0.01, 0.1, 4.0, 1.0 / 6, 0.2), 0.2);   // floor 0.267 above the ceiling: the ceiling wins
}

TEST(RunSmoothedCurvature, BuildsUpAcrossTheArcsStartOverTheLength) {
  // 20 m along +X, a left corner of radius 6 m (the turn): the arc runs from s = 14 m
  // for 3π m. Averaged over 4 m, the curvature is 0 until 2 m before the arc, about half of 1/6
  // at its start, and 1/6 from 2 m into it; length 0 is the path's own curvature.
  const GroundPath path({{0, 0, 0}, {20, 0, 6}, {20, 30, 0}});
  const double arcStart = 14, kappa = 1.0 / 6;
  EXPECT_EQ(smoothedCurvature(path, arcStart - 2.3, 4.0), 0.0);
  EXPECT_EQ(smoothedCurvature(path, 5.0, 4.0), 0.0);
  EXPECT_NEAR(smoothedCurvature(path, arcStart, 4.0), kappa * 9 / 17, 1e-12);  // 9 of its 17 points on the arc
  EXPECT_NEAR(smoothedCurvature(path, arcStart + 2.1, 4.0), kappa, 1e-12);
  EXPECT_NEAR(smoothedCurvature(path, arcStart + 1.0, 4.0), kappa * 13 / 17, 1e-12);
  EXPECT_EQ(smoothedCurvature(path, arcStart - 0.5, 0.0), 0.0);
  EXPECT_EQ(smoothedCurvature(path, arcStart + 0.5, 0.0), kappa);
}

TEST(RunSmoothedHeading, TurnsAlongThePathTheSmoothedCurvatureDraws) {
  // The same fillet: the heading is 0 before the arc and κ (s − 14) on it. Averaged over 4 m it
  // is still 0 more than 2 m before the arc, the heading itself where the window lies on the arc
  // (it is linear there), and at the arc's start the mean of κ·max(0, x) over the 17 points
  // x = −2 … 2 (9 κ / 17: 0.25 + 0.5 + … + 2 over 17).
  const GroundPath path({{0, 0, 0}, {20, 0, 6}, {20, 30, 0}});
  const double arcStart = 14, kappa = 1.0 / 6;
  EXPECT_EQ(smoothedHeadingChange(path, 5.0, arcStart - 2.3, 4.0), 0.0);
  EXPECT_NEAR(smoothedHeadingChange(path, arcStart, arcStart + 4.0, 4.0), kappa * 4.0, 1e-9);
  EXPECT_NEAR(smoothedHeadingChange(path, arcStart, arcStart, 4.0), kappa * 9 / 17, 1e-9);
  // Relative to s0's heading, wrapped: from 1 m into the arc back to before it.
  EXPECT_NEAR(smoothedHeadingChange(path, arcStart + 1.0, arcStart - 3.0, 4.0), -kappa * 1.0, 1e-9);
  // Length 0: the path's own heading change; past the arc the full quarter turn.
  EXPECT_NEAR(smoothedHeadingChange(path, arcStart, arcStart + 2.0, 0.0), kappa * 2.0, 1e-9);
  EXPECT_NEAR(smoothedHeadingChange(path, 0.0, 40.0, 4.0), M_PI / 2, 1e-9);
}

TEST(RunVirtualPivot, AimsTheGroundForceAtThePivotAndHoldsItsMomentAtTheHip) {
  // Heading +X (across = +Y), the roll axis +X. A foot 0.2 m right of the COM's line pushes
  // 1000 N up and 100 N forward; the pivot is 1.3 m above the ground on that line.
  const SimTK::Vec3 across(0, 1, 0), axis(1, 0, 0), foot(0, -0.2, 0), pivot(0, 0, 1.3), force(100, 0, 1000);
  // A hip on the line from the foot to the pivot: the aimed force runs along the leg, no torque.
  const SimTK::Vec3 onLine = foot + 0.7 * (pivot - foot);
  EXPECT_NEAR(virtualPivotHipTorque(foot, force, pivot, onLine, across, axis), 0.0, 1e-9);
  // A hip 0.09 m left of the COM at 0.9 m: the aimed force is 1000 N up and 1000 × 0.2 / 1.3 N to
  // the left; its moment about the hip, (H − P) × F, by hand: y_HP F_z − z_HP F_y.
  const SimTK::Vec3 hip(0, 0.09, 0.9);
  EXPECT_NEAR(virtualPivotHipTorque(foot, force, pivot, hip, across, axis), 0.29 * 1000 - 0.9 * 1000 * 0.2 / 1.3, 1e-9);
  // Only the sideways part is replaced: a measured sideways force does not change the answer.
  EXPECT_NEAR(virtualPivotHipTorque(foot, force + SimTK::Vec3(0, 400, 0), pivot, hip, across, axis),
              virtualPivotHipTorque(foot, force, pivot, hip, across, axis), 1e-9);
  // About an axis across the body (pitch) the forward push counts: z_HP F_x − x_HP F_z.
  EXPECT_NEAR(virtualPivotHipTorque(foot, force, pivot, hip, across, SimTK::Vec3(0, 1, 0)), 0.9 * 100, 1e-9);
}

TEST(RunVirtualPivot, TiltsThePivotOutOfTheCurveByTheLeansShortfall) {
  // An upright pelvis where a left lean of 15° is asked for (roll −15°): with gain 2 the axis
  // turns 30° about the heading's x axis, towards −y, the outside of a left turn.
  const double deg = M_PI / 180;
  const SimTK::Vec3 up(0, 0, 1);
  const SimTK::Vec3 tilted = leanTiltedPivotAxis(up, 0.0, -15 * deg, 2.0);
  EXPECT_NEAR(tilted[0], 0.0, 1e-12);
  EXPECT_NEAR(tilted[1], -std::sin(30 * deg), 1e-12);
  EXPECT_NEAR(tilted[2], std::cos(30 * deg), 1e-12);
  // Leaned as asked, or gain 0: the pelvis's own axis. Over-leaned (−25° for −15°): tilted in.
  const SimTK::Vec3 leaned(0, std::sin(15 * deg), std::cos(15 * deg));
  EXPECT_NEAR((leanTiltedPivotAxis(leaned, -15 * deg, -15 * deg, 2.0) - leaned).norm(), 0.0, 1e-12);
  EXPECT_NEAR((leanTiltedPivotAxis(up, 0.0, -15 * deg, 0.0) - up).norm(), 0.0, 1e-12);
  EXPECT_GT(leanTiltedPivotAxis(up, -25 * deg, -15 * deg, 1.0)[1], 0.0);
}

TEST(RunCurveLean, LeansIntoTheCurveLikeABalancedPointMass) {
  // 4 m/s on a left turn of radius 6 m: v²/R = 2.667 m/s², lean atan(2.667/9.807) = 15.2°, to the
  // left (negative roll about the heading's x axis).
  EXPECT_NEAR(curveLean(4.0, 1.0 / 6.0), -std::atan(16.0 / 6.0 / 9.80665), 1e-12);
  EXPECT_NEAR(curveLean(4.0, 1.0 / 6.0) * 180 / M_PI, -15.2, 0.05);
  EXPECT_NEAR(curveLean(4.0, -1.0 / 6.0), -curveLean(4.0, 1.0 / 6.0), 1e-12);
  EXPECT_EQ(curveLean(4.0, 0.0), 0.0);
}

TEST(RunAccelerationLean, LeansLikeAPointMassItsGroundForceAccelerates) {
  // 1 m/s² forward: the ground force tilts atan(1/9.807) = 5.8° forward; braking leans back.
  EXPECT_NEAR(accelerationLean(1.0) * 180 / M_PI, 5.82, 0.01);
  EXPECT_NEAR(accelerationLean(-1.0), -accelerationLean(1.0), 1e-12);
  EXPECT_EQ(accelerationLean(0.0), 0.0);
}

TEST(RunPacing, AsksForNoMoreThanTheLeadAboveAndTheTrailBelowTheMeasuredSpeed) {
  // Slowing from 4 to 3 m/s with a 0.1 m/s trail: the runner at 3.8 is asked for 3.7, not 3.
  EXPECT_DOUBLE_EQ(pacedSpeed(3.0, 3.8, 10.0, 0.1), 3.7);
  // Speeding up with a 0.5 m/s lead: at 3.2, 3.7 is asked for, not 5.
  EXPECT_DOUBLE_EQ(pacedSpeed(5.0, 3.2, 0.5, 0.1), 3.7);
  // Within the bounds the shot's speed is asked for as it is.
  EXPECT_DOUBLE_EQ(pacedSpeed(3.05, 3.0, 0.5, 0.1), 3.05);
}

TEST(RunParameters, ReadsTheDataFileInDegrees) {
  const RunParameters p = loadRunParameters(std::string(ATHLETICS_SOURCE_DIR) + "/assets/behaviours/run.yaml");
  EXPECT_GT(p.legLengthTouchdown, 0.7);
  EXPECT_LT(p.legLengthTouchdown, 0.875);  // shorter than the straight leg (thigh + shank)
  EXPECT_GT(p.toeContactFraction, 0.29);   // the paper: 30–50 % of the expected stance
  EXPECT_LT(p.toeContactFraction, 0.51);
  EXPECT_LT(std::abs(p.bodyPitch), 0.5);   // radians, not degrees
}

// by_speed: sets of constants at some speeds, interpolated linearly in the desired speed and
// held beyond the ends; keys not listed in an entry keep the base value.
TEST(RunSchedule, InterpolatesTheBySpeedSetsAndHoldsBeyondTheEnds) {
  const auto path = std::filesystem::temp_directory_path() / "athletics_run_schedule.yaml";
  std::ifstream in(std::string(ATHLETICS_SOURCE_DIR) + "/assets/behaviours/run.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find("\nby_speed:")) + "\n";  // the base set only; this test's own entries follow
  text += "by_speed:\n  - {speed: 3.0, speed_gain: 0.05}\n  - {speed: 5.0, speed_gain: 0.09, body_pitch_deg: 10}\n";
  std::ofstream(path) << text;
  const RunSchedule schedule = loadRunSchedule(path.string());
  const RunParameters& base = schedule.base;
  EXPECT_NEAR(schedule.at(2.0).speedGain, 0.05, 1e-12);
  EXPECT_NEAR(schedule.at(4.0).speedGain, 0.07, 1e-12);
  EXPECT_NEAR(schedule.at(6.0).speedGain, 0.09, 1e-12);
  EXPECT_NEAR(schedule.at(3.0).bodyPitch, base.bodyPitch, 1e-12);            // not listed at 3: the base
  EXPECT_NEAR(schedule.at(4.0).bodyPitch, 0.5 * (base.bodyPitch + 10 * M_PI / 180), 1e-12);  // degrees in the file
  EXPECT_EQ(schedule.at(4.0).legLengthTouchdown, base.legLengthTouchdown);
  // Speeds must increase; entries name only constants.
  std::ofstream(path) << text + "  - {speed: 4.0, speed_gain: 0.1}\n";
  EXPECT_THROW(loadRunSchedule(path.string()), InputError);
  std::ofstream(path) << text.substr(0, text.size() - 1) + "\n  - {speed: 6.0, speed_gian: 0.1}\n";
  EXPECT_THROW(loadRunSchedule(path.string()), InputError);
  std::filesystem::remove(path);
}

// tight_curve: keys an entry replaces near a tight arc (round 29), interpolated like the entry's
// own; an entry without them gives the same set either way; a tight_curve that is not a map, or
// names no constant, or a tight_curve_curvature outside the run map, is an error.
TEST(RunSchedule, ReadsTheTightCurveKeysOfAnEntry) {
  const auto path = std::filesystem::temp_directory_path() / "athletics_run_tight_curve.yaml";
  std::ifstream in(std::string(ATHLETICS_SOURCE_DIR) + "/assets/behaviours/run.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find("\nby_speed:")) + "\n";
  std::ofstream(path) << text + "by_speed:\n  - {speed: 3.0, roll_gain: 0.5}\n  - {speed: 5.0, roll_gain: 0.7, tight_curve: {roll_gain: 0.3, vpp_lean_gain: 2}}\n";
  const RunSchedule schedule = loadRunSchedule(path.string());
  EXPECT_NEAR(schedule.at(5.0).rollGain, 0.7, 1e-12);
  EXPECT_NEAR(schedule.tightAt(5.0).rollGain, 0.3, 1e-12);
  EXPECT_NEAR(schedule.tightAt(5.0).vppLeanGain, 2.0, 1e-12);
  EXPECT_NEAR(schedule.tightAt(4.0).rollGain, 0.4, 1e-12);  // halfway from 3.0's 0.5 (no tight keys) to 0.3
  EXPECT_NEAR(schedule.tightAt(3.0).rollGain, schedule.at(3.0).rollGain, 1e-12);
  EXPECT_NEAR(schedule.at(5.0).vppLeanGain, schedule.base.vppLeanGain, 1e-12);
  for (const char* bad : {"tight_curve: 0.3", "tight_curve: {roll_gian: 0.3}", "tight_curve_curvature: 0.1",
                          "tight_curve: {tight_curve_curvature: 0.1}"}) {
    std::ofstream(path) << text + "by_speed:\n  - {speed: 3.0, " + bad + "}\n";
    EXPECT_THROW(loadRunSchedule(path.string()), InputError) << bad;
  }
  std::filesystem::remove(path);
}

// steady_share: the speed integral's steady share by speed (round 21), interpolated linearly
// and held beyond the ends; rows are [speed, share] at increasing speeds, else an error that
// names the row's line.
TEST(RunSchedule, ReadsTheSteadyShareTable) {
  const auto path = std::filesystem::temp_directory_path() / "athletics_run_steady_share.yaml";
  std::ifstream in(std::string(ATHLETICS_SOURCE_DIR) + "/assets/behaviours/run.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find("\nsteady_share:")) + "\n";  // everything but the shipped table
  std::ofstream(path) << text + "steady_share: [[3.0, 0.0], [4.0, -0.1]]\n";
  const RunSchedule schedule = loadRunSchedule(path.string());
  EXPECT_NEAR(schedule.steadyShareAt(3.5), -0.05, 1e-12);
  EXPECT_NEAR(schedule.steadyShareAt(2.0), 0.0, 1e-12);
  EXPECT_NEAR(schedule.steadyShareAt(6.0), -0.1, 1e-12);
  const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
  for (const char* bad : {"[[4.0, 0.0], [3.0, -0.1]]", "[[3.0, 0.0], [4.0]]", "[[3.0, zero]]"}) {
    std::ofstream(path) << text + "steady_share:\n  " + bad + "\n";
    try {
      loadRunSchedule(path.string());
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find("increasing speeds"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
}

TEST(RunParameters, RejectsAnUnknownConstant) {
  const auto path = std::filesystem::temp_directory_path() / "athletics_run_params_unknown.yaml";
  std::ifstream in(std::string(ATHLETICS_SOURCE_DIR) + "/assets/behaviours/run.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text += "  speed_gian: 0.1\n";
  std::ofstream(path) << text;
  EXPECT_THROW(loadRunParameters(path.string()), InputError);
  std::filesystem::remove(path);
}

// The first ~0.8 s of a 4 m/s run: the runner starts in mid-stance on the left leg, pushes
// off, flies, lands on the right and pushes off again.
TEST(RunStateMachine, StancePhasesLiftoffAndTouchdownInFigure3Order) {
  const Shot shot = run_testing::straightRunShot("run_state_machine", 4.0, 0.8, true);
  SimConfig config;
  config.projectRoot = ATHLETICS_SOURCE_DIR;
  const SimRecording recording = runSimulation(shot, config);
  const std::vector<StateEvent>& events = recording.actors.at(0).events;
  ASSERT_FALSE(events.empty());
  // Every transition is one of Figure 3's arrows (plus toe ↔ unloading if the load comes back).
  const auto allowed = [](const std::string& from, const std::string& to) {
    static const std::vector<std::pair<std::string, std::string>> arrows = {
        {"flight", "loading"}, {"loading", "heel"}, {"loading", "heel_toe"}, {"loading", "flight"},
        {"heel", "heel_toe"},  {"heel", "toe"},     {"heel_toe", "toe"},     {"toe", "unloading"},
        {"unloading", "toe"},  {"unloading", "flight"}};
    for (const auto& [a, b] : arrows)
      if (a == from && b == to) return true;
    return false;
  };
  int liftoffs = 0, touchdowns = 0;
  double firstLiftoff = -1, firstTouchdown = -1;
  for (const StateEvent& event : events) {
    EXPECT_TRUE(allowed(event.from, event.to)) << event.from << " → " << event.to << " at " << event.time;
    if (event.to == "flight") {
      ++liftoffs;
      if (firstLiftoff < 0) firstLiftoff = event.time;
    }
    if (event.to == "loading") {
      ++touchdowns;
      if (firstTouchdown < 0) firstTouchdown = event.time;
    }
  }
  // Push-off from the start pose, a flight, a second stance.
  EXPECT_GE(liftoffs, 2);
  EXPECT_GE(touchdowns, 1);
  ASSERT_GT(firstLiftoff, 0);
  EXPECT_GT(firstTouchdown, firstLiftoff + 0.03);  // a real flight phase, not a bounce
  // The toe-contact transition happens in every stance (thrust after heel-and-toe).
  int toe = 0;
  for (const StateEvent& event : events) toe += event.to == "toe";
  EXPECT_GE(toe, 2);
}

// A running start is an estimated initial condition, the controller's speed integral included:
// at 4 m/s it begins at its steady share (the 4.0 set's speed_integral_start, round 17),
// so the first steps do not brake. At 4 m/s the slowest 0.25 s mean forward speed of the first
// 2 s is 3.58 m/s; from an integral of 0 it was 3.09 m/s (docs/running.md, round 17).
TEST(RunStart, KeepsItsSpeedThroughTheFirstSteps) {
  const Shot shot = run_testing::straightRunShot("run_start_speed", 4.0, 2.0, false);
  SimConfig config;
  config.projectRoot = ATHLETICS_SOURCE_DIR;
  const SimRecording recording = runSimulation(shot, config);  // a fall throws
  const std::vector<double>& velocity = recording.actors.at(0).comVelocity;
  const std::size_t window = 60;  // 0.25 s at 240 Hz
  ASSERT_GT(recording.time.size(), 4 * window);
  double slowest = 1e9;
  for (std::size_t i = 0; i + window <= recording.time.size(); ++i) {
    double sum = 0;
    for (std::size_t j = i; j < i + window; ++j) sum += velocity[3 * j];
    slowest = std::min(slowest, sum / window);
  }
  EXPECT_GT(slowest, 3.4);
}

// 7 s from a running start at 4 m/s with one more choreography key (YAML, indented as a key of
// the list): the recording and the mean forward speed over its last second, 6-7 s.
struct FromFourMetresPerSecond {
  SimRecording recording;
  double meanOverLastSecond = 0;
};
FromFourMetresPerSecond runFromFourMetresPerSecond(const std::string& name, const std::string& secondKey) {
  const Shot shot = run_testing::runShot(name, 7.0,
                                         "    start: {position: [0, 0], heading: 0, speed: 4.0}\n"
                                         "    choreography:\n"
                                         "      - {time: 0, speed: 4.0, heading: 0, ramp: 0}\n" + secondKey);
  SimConfig config;
  config.projectRoot = ATHLETICS_SOURCE_DIR;
  FromFourMetresPerSecond run{runSimulation(shot, config)};  // a fall throws
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < run.recording.time.size(); ++i)
    if (run.recording.time[i] >= 6.0) sum += run.recording.actors.at(0).comVelocity[3 * i], ++n;
  EXPECT_GT(n, 0);
  run.meanOverLastSecond = n ? sum / n : 0.0;
  return run;
}

// The sim stage on a test shot, with the assets of the source tree.
SimRecording simulateFromTheSourceTree(const Shot& shot) {
  SimConfig config;
  config.projectRoot = ATHLETICS_SOURCE_DIR;
  return runSimulation(shot, config);
}

// A standing start (start.speed 0) asked for `speed` m/s from t = 0, simulated for `seconds`.
SimRecording standingStart(const std::string& name, double seconds, const std::string& speed) {
  return simulateFromTheSourceTree(run_testing::runShot(name, seconds,
                                                        "    start: {speed: 0}\n"
                                                        "    choreography:\n      - {time: 0, speed: " + speed + ", ramp: 0}\n"));
}

// A controller signal of the recording (actors/NAME/controller/SIGNAL in the cache) at the
// first sample at or after `time`.
double signalAt(const SimRecording& recording, const std::string& name, double time) {
  const ActorTrack& actor = recording.actors.at(0);
  for (const SignalTrack& signal : actor.signals) {
    if (signal.name != name) continue;
    for (std::size_t i = 0; i < recording.time.size(); ++i)
      if (recording.time[i] >= time - 1e-9) return signal.values.at(i);
    ADD_FAILURE() << "no sample at " << time << " s";
    return NAN;
  }
  ADD_FAILURE() << "no controller signal '" << name << "'";
  return NAN;
}

// A paced slow-down brakes as the runner slows: the speed integral's share rises at
// descent_integral_rate (0.05 m/s) towards the steady share of the speed asked for now (round 19).
// 4 -> 3 m/s (a key at 2 s, 1 s ramp): the mean forward speed over 6-7 s is 3.36 m/s. With the
// rate off (0) the runner is at 4.16 m/s there: the integral climbs the 0.1 m to the 3 m/s
// share at 0.01 m/s.
TEST(RunSpeedChange, APacedSlowDownBrakesAsTheRunnerSlows) {
  const FromFourMetresPerSecond run = runFromFourMetresPerSecond("run_slow_down", "      - {time: 2, speed: 3.0, ramp: 1}\n");
  const double mean = run.meanOverLastSecond;
  std::printf("[ slow     ] 4 -> 3 m/s: mean %.3f m/s over 6-7 s\n", mean);
  EXPECT_LT(mean, 3.7);
  EXPECT_GT(mean, 2.9);  // slowing, not falling back below the speed asked for
  // The cache shows what the controller did: the shot's ramp, and the change paced, the speed
  // aimed for held between the measured one and the request.
  const SimRecording& recording = run.recording;
  EXPECT_DOUBLE_EQ(signalAt(recording, "requested_speed", 1.0), 4.0);
  EXPECT_NEAR(signalAt(recording, "requested_speed", 2.5), 3.5, 1e-9);
  EXPECT_DOUBLE_EQ(signalAt(recording, "requested_speed", 4.0), 3.0);
  EXPECT_EQ(signalAt(recording, "pacing", 1.0), 0.0);
  EXPECT_EQ(signalAt(recording, "pacing", 3.0), 1.0);
  const double desired = signalAt(recording, "desired_speed", 3.0), measured = signalAt(recording, "forward_speed", 3.0);
  EXPECT_GE(desired, 3.0 - 1e-9);
  EXPECT_LT(desired, measured);  // braking: aimed below the measured speed
  EXPECT_EQ(signalAt(recording, "stop_phase", 6.0), 0.0);
}

// A change of speed beyond check's limits (shot.hpp): a running start at `from` m/s, a key at
// `keyTime` s ramping to `to` over 2 s; returns the mean forward speed from `meanFrom` s to the end.
double meanSpeedAfterAChange(const char* name, double seconds, double from, double to, double keyTime, double meanFrom) {
  char actor[256];
  std::snprintf(actor, sizeof actor,
                "    start: {speed: %g}\n"
                "    beyond_limits: true\n"
                "    choreography:\n"
                "      - {time: 0, speed: %g, ramp: 0}\n"
                "      - {time: %g, speed: %g, ramp: 2}\n",
                from, from, keyTime, to);
  const Shot shot = run_testing::runShot(name, seconds, actor);
  SimConfig config;
  config.projectRoot = ATHLETICS_SOURCE_DIR;
  const SimRecording run = runSimulation(shot, config);  // a fall throws
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < run.time.size(); ++i)
    if (run.time[i] >= meanFrom) sum += run.actors.at(0).comVelocity[3 * i], ++n;
  EXPECT_GT(n, 0);
  return n > 0 ? sum / n : 0.0;
}

// A pinned speed-up (round 21): from 3 to 5 m/s. Above 4.5 m/s asked for, the speed integral's
// share is held at its measured steady value and the foot lands no further behind the hip than
// 0.03 m: the runner gets to 5 m/s (mean over 4-7 s 5.017 m/s). Unpinned (pinned_pacing_above
// 10) the integral winds to its limit, the feet land behind the COM and he falls forward at 3.4 s.
TEST(RunSpeedChange, APinnedSpeedUpGetsToFiveMetresPerSecond) {
  const double mean = meanSpeedAfterAChange("run_speed_up_to_5", 7.0, 3.0, 5.0, 1.0, 4.0);
  std::printf("[ speed-up ] 3 -> 5 m/s: mean %.3f m/s over 4-7 s\n", mean);
  EXPECT_NEAR(mean, 5.0, 0.05 * 5.0);
}

// A pinned speed-up from 4 m/s (round 22), a key at 4 s: the 4.0 set's speedup_placement_min
// keeps the foot landing at least 0.04 m ahead of the hip: mean 5.013 m/s over 9-12 s. With the
// 3 m/s gait's -0.03 m the 4 m/s gait, pitched 15° forward, falls forward at 7.30 s. (With the
// key at 1 or 2 s, in the running start's first seconds, 5 and 6 of 8 nudges hold: round 22.)
TEST(RunSpeedChange, APinnedSpeedUpFromFourGetsToFive) {
  const double mean = meanSpeedAfterAChange("run_speed_up_from_4", 12.0, 4.0, 5.0, 4.0, 9.0);
  std::printf("[ speed-up ] 4 -> 5 m/s: mean %.3f m/s over 9-12 s\n", mean);
  EXPECT_NEAR(mean, 5.0, 0.03 * 5.0);
}

// A pinned slow-down (round 22): from 5 to 4 m/s. The share is steady_share's +
// slowdown_share_offset and the push-off's thrust scale at most thrust_scale_steady: mean
// 4.015 m/s over the last 3 s. Without them (both 0) the share pinned to the steady one of the
// measured speed has nothing to brake with: 4.302 m/s, and it fails.
TEST(RunSpeedChange, APinnedSlowDownFromFiveComesDownToFour) {
  const double mean = meanSpeedAfterAChange("run_slow_down_from_5", 12.0, 5.0, 4.0, 1.0, 9.0);
  std::printf("[ slow-down ] 5 -> 4 m/s: mean %.3f m/s over 9-12 s\n", mean);
  EXPECT_NEAR(mean, 4.0, 0.03 * 4.0);
}

// A stop from faster than stop_approach_speed (3 m/s) + 0.2 first slows to it, paced like a
// shot's own slow-down, and brakes into the stand only from there: the stop's steps were tuned
// from 3 m/s, and from 4 m/s they fell while braking (docs/running.md, round 20). A stop key at
// 1 s at 4 m/s: over 6-7 s the runner still runs (3 flights) at 3.30 m/s. With the approach off
// (stop_approach_speed 0) the stop brakes at once: 1.42 m/s there.
TEST(RunStop, FromFourMetresPerSecondFirstSlowsToTheApproachSpeed) {
  const FromFourMetresPerSecond run = runFromFourMetresPerSecond("run_stop_approach", "      - {time: 1, stop: true}\n");
  int flights = 0;
  for (const StateEvent& e : run.recording.actors.at(0).events) flights += e.time >= 6.0 && e.to == "flight";
  std::printf("[ approach ] stop key at 1 s from 4 m/s: mean %.3f m/s over 6-7 s, %d flights\n", run.meanOverLastSecond, flights);
  EXPECT_LT(run.meanOverLastSecond, 3.7);  // slowing towards the approach speed
  EXPECT_GT(run.meanOverLastSecond, 2.8);  // but not braking into the stop yet
  EXPECT_GE(flights, 2);                   // running, not stopped
  // The stop's phase and the approach speed it asks for, as the cache records them.
  EXPECT_EQ(signalAt(run.recording, "stop_phase", 0.5), 0.0);
  EXPECT_EQ(signalAt(run.recording, "stop_phase", 6.5), 1.0);  // slowing to the approach speed
  EXPECT_DOUBLE_EQ(signalAt(run.recording, "requested_speed", 0.5), 4.0);
  EXPECT_DOUBLE_EQ(signalAt(run.recording, "requested_speed", 2.0), 3.0);
}

// On a path the cache records where the runner is along it and off it, as the controller sees
// them: for a path along +X from the origin, the COM's x and y at every sample (a running start
// at 3 m/s, 3 s).
TEST(RunPathSignals, AreTheComsArcLengthAndOffsetAcrossThePath) {
  const Shot shot = run_testing::runShot("run_path_signals", 3.0,
                                         "    start: {speed: 3.0}\n"
                                         "    path:\n"
                                         "      points: [[0, 0], [60, 0]]\n"
                                         "      stop_at_end: false\n"
                                         "    choreography:\n"
                                         "      - {time: 0, speed: 3.0, ramp: 0}\n");
  const SimRecording recording = simulateFromTheSourceTree(shot);  // a fall throws
  const ActorTrack& actor = recording.actors.at(0);
  for (double t : {0.5, 1.5, 3.0}) {
    const std::size_t i = static_cast<std::size_t>(std::lround(t * recording.sampleRate));
    EXPECT_NEAR(signalAt(recording, "path_arc_length", t), actor.com[3 * i], 1e-9) << t;
    EXPECT_NEAR(signalAt(recording, "path_lateral_error", t), actor.com[3 * i + 1], 1e-9) << t;
  }
  EXPECT_GT(signalAt(recording, "path_arc_length", 3.0), 7.5);  // running on along it
}

// The stand's hold brakes a stop's landing with the ankles (stand.yaml take_over
// hold_ankle_com_*, round 23): a running start at 2.975 m/s, a stop key at 2 s, 11 s (the suite's
// stop_3 at one of its nudges): the stand takes over and the COM is still (under 0.1 m/s) over
// the last 2 s. With both gains 0 this trial falls at 8.74 s, forward over the feet.
TEST(RunStop, TheHoldBrakesTheLandingWithTheAnkles) {
  const Shot shot = run_testing::runShot("run_stop_hold", 11.0,
                                         "    start: {position: [0, 0], heading: 0, speed: 2.975}\n"
                                         "    choreography:\n"
                                         "      - {time: 0, speed: 2.975, heading: 0, ramp: 0}\n"
                                         "      - {time: 2, stop: true}\n");
  const SimRecording recording = simulateFromTheSourceTree(shot);  // a fall throws
  const ActorTrack& actor = recording.actors.at(0);
  EXPECT_EQ(signalAt(recording, "stop_phase", 10.9), 3.0);
  double fastest = 0;
  for (std::size_t i = 0; i < recording.time.size(); ++i)
    if (recording.time[i] >= 9.0) fastest = std::max(fastest, std::hypot(actor.comVelocity[3 * i], actor.comVelocity[3 * i + 1]));
  std::printf("[ stop     ] 2.975 m/s, stop key at 2 s: fastest COM speed over 9-11 s %.3f m/s\n", fastest);
  EXPECT_LT(fastest, 0.1);
}

// The standing start (start.speed 0): the stand behaviour leans the body forward ('start'),
// the left foot pushes once the COM is ahead of it while the right swings through and lands
// (a walking step: the left stance ends in the right's loading, no flight), then the runner
// runs: flights, and the COM well on its way after 3.5 s, without a fall.
TEST(RunStandingStart, LeansTakesAWalkingStepAndRuns) {
  const SimRecording recording = standingStart("run_standing_start", 3.5, "3.0");  // a fall throws
  const std::vector<StateEvent>& events = recording.actors.at(0).events;
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].from, "start");
  EXPECT_GT(events[0].time, 0.3);  // the lean takes a while
  EXPECT_LT(events[0].time, 1.5);
  bool walkingStep = false;
  int flights = 0;
  for (std::size_t i = 1; i < events.size(); ++i) {
    const StateEvent& e = events[i];
    if (e.to == "loading" && e.from != "flight" && flights == 0) walkingStep = true;
    flights += e.to == "flight" && e.from == "unloading";
  }
  EXPECT_TRUE(walkingStep) << "the first step lands before the left foot leaves the ground";
  EXPECT_GE(flights, 3);
  const std::vector<double>& com = recording.actors.at(0).com;
  const double x = com[com.size() - 3];
  EXPECT_GT(x, 3.0) << "COM x at the end";
  const double startX = com[0];
  EXPECT_LT(std::abs(startX), 0.1);
  // The set phase is the stand behaviour's: its signals, recorded beside the runner's, show the
  // capture point inside the feet before the lean carries it out.
  EXPECT_EQ(signalAt(recording, "stop_phase", 0.1), 0.0);
  EXPECT_GT(signalAt(recording, "stand_capture_margin", 0.1), 0.0);
}

// The standing start's ramp up (run.yaml start_acceleration) is the start's own, not a change
// of speed to pace (governSpeed()). A shot asking for 3.01 m/s over a 1 s ramp (from the
// default 3 m/s) runs the same start as one asking for 3 m/s, up to where the ramp up
// reaches 3 m/s (1.7 s after the first step, past this test's 2.4 s). Before round 11 the
// 3.01 m/s key paced the start (and leaned it forward), so the acceptance stop's neighbours
// ran another start than its own trial (docs/running.md, round 11).
TEST(RunStandingStart, IsNotPacedByASpeedKeysRamp) {
  const auto comOf = [](const std::string& speed) {
    const Shot shot = run_testing::runShot("run_standing_start_ramp", 2.4,
                                           "    start: {speed: 0}\n"
                                           "    choreography:\n      - {time: 0, speed: " + speed + ", ramp: 1}\n");
    SimConfig config;
    config.projectRoot = ATHLETICS_SOURCE_DIR;
    return runSimulation(shot, config).actors.at(0).com;
  };
  const std::vector<double> exact = comOf("3.0"), nudged = comOf("3.01");
  ASSERT_EQ(exact.size(), nudged.size());
  ASSERT_GT(exact[exact.size() - 3] - exact[0], 0.5) << "the runner is under way";
  for (std::size_t i = 0; i < exact.size(); ++i)
    ASSERT_EQ(exact[i], nudged[i]) << "COM component " << i % 3 << " of sample " << i / 3;
}

// A standing start to faster than start_stage_speed + 0.2 (3 m/s in run.yaml) runs at the stage
// speed first: the speed asked for is 3 m/s until start_stage_hold (2 s) after the ramp up has
// reached it, then it changes up as a paced key would (start_stage_rate 0.5 m/s²: 3 -> 4 m/s over
// 2 s). Ramped straight to 4 m/s the runner stalled at 2.8 m/s in the 4.0 set's gait and surged
// to 5.2 m/s (docs/running.md, round 25).
TEST(RunStandingStart, ToFourMetresPerSecondRunsAtTheStageSpeedFirst) {
  const SimRecording recording = standingStart("run_standing_start_stage", 6.5, "4.0");  // a fall throws
  const std::vector<StateEvent>& events = recording.actors.at(0).events;
  ASSERT_FALSE(events.empty());
  ASSERT_EQ(events[0].from, "start");
  const RunParameters p = loadRunParameters(std::string(ATHLETICS_SOURCE_DIR) + "/assets/behaviours/run.yaml");
  ASSERT_EQ(p.startStageSpeed, 3.0);
  ASSERT_EQ(p.startStageRate, 0.5);  // the change up to 4 m/s takes 2 s
  const double firstStep = events[0].time;
  const double changeStart = firstStep + p.startStageSpeed / p.startAcceleration + p.startStageHold;
  ASSERT_LT(changeStart + 1.0, 6.5);
  EXPECT_DOUBLE_EQ(signalAt(recording, "requested_speed", 0.1), 3.0);
  EXPECT_DOUBLE_EQ(signalAt(recording, "requested_speed", changeStart - 0.05), 3.0);
  EXPECT_EQ(signalAt(recording, "pacing", changeStart - 0.05), 0.0);
  const double midway = signalAt(recording, "requested_speed", changeStart + 1.0);  // halfway through the 2 s ramp
  EXPECT_NEAR(midway, 3.5, 0.05);
  EXPECT_EQ(signalAt(recording, "pacing", changeStart + 1.0), 1.0) << "the change up is paced as a key's";
}

}  // namespace
}  // namespace athletics::sim
