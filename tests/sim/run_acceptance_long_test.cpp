// Acceptance (issue 4 §3) beyond the steady speeds of run_speed_long_test.cpp: a 90° turn, a
// speed change, a start from standing with a stop, a push while running and the default shot's run. Long: ctest -L long.
// Kept honest: they fail until the runner can do it; each reports how far it got.
// docs/running.md ("Status") says where the runner stands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "athletics/errors.hpp"
#include "athletics/path.hpp"
#include "athletics/sim.hpp"
#include "run_test_shot.hpp"

namespace athletics {
namespace {

// Runs the shot; on a fall, fails the test with how far the run got.
SimRecording runOrReport(const Shot& shot, bool& fell) {
  SimConfig config;
  config.projectRoot = ATHLETICS_SOURCE_DIR;
  SimRecording partial;
  config.recordingOnFailure = &partial;
  fell = false;
  try {
    return runSimulation(shot, config);
  } catch (const RunError& error) {
    fell = true;
    ADD_FAILURE() << shot.name << ": stopped after " << (partial.time.empty() ? 0 : partial.time.back()) << " s of "
                  << shot.duration() << ": " << error.what();
    return partial;
  }
}

// Runs the shot and prints and returns the COM's worst distance from its path after the first
// second (the start's first steps); a fall fails the test (runOrReport) and is measured up to it.
double worstOffThePath(const Shot& shot, const char* label) {
  bool fell = false;
  const SimRecording run = runOrReport(shot, fell);
  const GroundPath path(shot.actors[0].path->waypoints);
  double worst = 0, s = 0;
  for (std::size_t i = 0; i < run.time.size(); ++i) {
    const double* com = &run.actors.at(0).com[3 * i];
    const GroundPath::Projection here = path.project({com[0], com[1]}, s);
    s = here.s;
    if (run.time[i] > 1.0) worst = std::max(worst, std::abs(here.lateralError));
  }
  std::printf("[ %-8s ] worst lateral error %.3f m (%s)\n", label, worst, fell ? "fell" : "no fall");
  return worst;
}

// A 90° turn of radius 6 m at 4 m/s: no fall, lateral path error below 0.3 m.
TEST(RunAcceptance, NinetyDegreeTurnOfRadiusSixAtFourMetresPerSecond) {
  // athletics check rejects this turn: 4²/6 = 2.67 m/s² is beyond kRunMaxLateralAcceleration
  // (0.5 m/s²), which is the run controller's measured capability (docs/running.md, round 19),
  // not the goal. This test measures the controller beyond that limit, as the issue asks:
  // the actor says beyond_limits: true (the arc fits: it needs 6 m of each segment).
  const Shot shot = run_testing::runShot("turn_6m", 10.0,
                                         "    start: {speed: 4.0}\n"
                                         "    beyond_limits: true\n"
                                         "    path: {points: [[0, 0], [20, 0], [20, 30]], corner_radius: 6, stop_at_end: false}\n"
                                         "    choreography:\n      - {time: 0, speed: 4.0, ramp: 0}\n");
  EXPECT_LT(worstOffThePath(shot, "turn"), 0.3);
}

// A 90° corner at athletics check's limit (0.5 m/s²) at 3 m/s, radius 18 m: the runner holds the
// line within 0.6 m (docs/running.md, round 25: 0.38-0.46 m over 13 nudged speeds with the path
// steering's sideways gain near curves, path_steer_gain; 1.41-1.71 m without it).
TEST(RunAcceptance, CornerAtChecksLimitAtThreeMetresPerSecondHoldsTheLine) {
  const Shot shot = run_testing::runShot("corner_3_r18", 13.75,
                                         "    start: {speed: 3.0}\n"
                                         "    path: {points: [[0, 0], [22, 0], [22, 44]], corner_radius: 18, stop_at_end: false}\n"
                                         "    choreography:\n      - {time: 0, speed: 3.0, ramp: 0}\n");
  EXPECT_LT(worstOffThePath(shot, "corner"), 0.6);  // a fall fails the test too (runOrReport)
}

// The fastest 1 s mean forward speed between `from` and `to` (s), m/s.
double fastestSecond(const SimRecording& run, double from, double to) {
  double fastest = 0;
  for (std::size_t i = 0; i < run.time.size(); ++i) {
    if (run.time[i] < from || run.time[i] + 1.0 > to) continue;
    double sum = 0;
    int n = 0;
    for (std::size_t j = i; j < run.time.size() && run.time[j] < run.time[i] + 1.0; ++j) sum += run.actors.at(0).comVelocity[3 * j], ++n;
    fastest = std::max(fastest, sum / n);
  }
  return fastest;
}

// The mean forward speed over the recording's last `seconds`.
double meanOverLast(const SimRecording& run, double seconds) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < run.time.size(); ++i)
    if (run.time[i] >= run.time.back() - seconds) sum += run.actors.at(0).comVelocity[3 * i], ++n;
  return n ? sum / n : 0.0;
}

// 3 m/s, up to `top` over 2 s from 4 s, back to 3 over 2 s from 10 s. athletics check rejects
// changes to or from above kRunMaxChangingSpeed (4.5 m/s) unless their other end is 4 m/s or
// less, and more than 1 m/s per key: the run controller's measured capability (shot.hpp), not
// the goal. A `top` above 4.5 m/s is asked for with beyond_limits,
// to go on measuring the controller beyond the limit, as the turn above does.
Shot speedChangeShot(const std::string& name, double seconds, double top) {
  char keys[256];
  std::snprintf(keys, sizeof keys,
                "    start: {speed: 3.0}\n%s"
                "    choreography:\n"
                "      - {time: 0, speed: 3.0, ramp: 0}\n"
                "      - {time: 4, speed: %g, ramp: 2}\n"
                "      - {time: 10, speed: 3.0, ramp: 2}\n",
                top > kRunMaxChangingSpeed ? "    beyond_limits: true\n" : "", top);
  return run_testing::runShot(name, seconds, keys);
}

// Speed 3 → 5 → 3 m/s, ramped, within one shot: no fall, the change is made (a 1 s mean within
// 3 % of 5 m/s before the ramp back) and undone (the last 3 s of 22 below 4 m/s, the middle of
// the two speeds). Above 4.5 m/s the change is pinned (docs/running.md, round 21).
TEST(RunAcceptance, SpeedChangeFromThreeToFiveAndBack) {
  bool fell = false;
  const SimRecording run = runOrReport(speedChangeShot("speed_change", 22.0, 5.0), fell);
  EXPECT_FALSE(fell);
  ASSERT_FALSE(run.time.empty());
  const double fastest = fastestSecond(run, 4.0, 10.0);
  const double last = meanOverLast(run, 3.0);
  std::printf("[ change   ] 3 -> 5 -> 3 m/s: fastest 1 s mean %.3f m/s, last 3 s %.3f m/s (%s)\n", fastest, last,
              fell ? "fell" : "no fall");
  EXPECT_GT(fastest, 0.97 * 5.0);
  EXPECT_LT(last, 4.0);
}

// Speed 3 → 4 → 3 m/s (docs/running.md, round 7: the change is paced): no fall, a 1 s mean
// within 3 % of 4 m/s before the ramp back, and back within 3 % of 3 m/s over the last 3 s.
TEST(RunAcceptance, SpeedChangeFromThreeToFourAndBack) {
  bool fell = false;
  const SimRecording run = runOrReport(speedChangeShot("speed_change_4", 22.0, 4.0), fell);
  EXPECT_FALSE(fell);
  ASSERT_FALSE(run.time.empty());
  const double fastest = fastestSecond(run, 4.0, 10.0);
  const double last = meanOverLast(run, 3.0);
  std::printf("[ change   ] 3 -> 4 -> 3 m/s: fastest 1 s mean %.3f m/s, last 3 s %.3f m/s (%s)\n", fastest, last,
              fell ? "fell" : "no fall");
  EXPECT_GT(fastest, 0.97 * 4.0);
  EXPECT_NEAR(last, 3.0, 0.03 * 3.0);
}

// From a standing pose: run 30 m, stop, stand balanced for 3 s (the stand behaviour's state at
// the end, the centre of mass nearly still).
TEST(RunAcceptance, StartFromStandingRunThirtyMetresStopAndStand) {
  const Shot shot = run_testing::runShot("start_stop", 20.0,
                                         "    start: {speed: 0}\n"
                                         "    path: {points: [[0, 0], [30, 0]], stop_at_end: true}\n"
                                         "    choreography:\n      - {time: 0, speed: 3.0, ramp: 1}\n");
  bool fell = false;
  const SimRecording run = runOrReport(shot, fell);
  ASSERT_FALSE(run.time.empty());
  const ActorTrack& man = run.actors.at(0);
  const double* com = &man.com[3 * (run.time.size() - 1)];
  EXPECT_GT(com[0], 29.0);
  // The last 3 s standing: the stand state, the COM slower than 0.1 m/s.
  const auto stand = std::find(man.stateNames.begin(), man.stateNames.end(), "stand");
  ASSERT_NE(stand, man.stateNames.end());
  for (std::size_t i = 0; i < run.time.size(); ++i) {
    if (run.time[i] < run.time.back() - 3.0) continue;
    ASSERT_EQ(man.stateNames[man.state[i]], "stand") << "at " << run.time[i] << " s";
    ASSERT_LT(std::hypot(man.comVelocity[3 * i], man.comVelocity[3 * i + 1]), 0.1) << "at " << run.time[i] << " s";
  }
}

// The default shot `track_run` (issue 4 §3): from a stand down the home straight at 4 m/s and
// round the whole 37.1 m curve onto the back straight, without a fall, within 0.5 m of the lane
// line once running; then it stops at the path's end (a slow-down to 3 m/s first, round 20) and
// stands balanced for the last 3 s (as StartFromStandingRunThirtyMetresStopAndStand).
TEST(RunAcceptance, DefaultShotTrackRunRunsTheCurveAndStops) {
  const Shot shot = loadShot(std::string(ATHLETICS_SOURCE_DIR) + "/shots/track_run.yaml", ATHLETICS_SOURCE_DIR);
  bool fell = false;
  const SimRecording run = runOrReport(shot, fell);
  ASSERT_FALSE(run.time.empty());
  const ActorTrack& man = run.actors.at(0);
  const GroundPath path(shot.actors.at(0).path->waypoints);
  const auto stand = std::find(man.stateNames.begin(), man.stateNames.end(), "stand");
  double worst = 0, s = 0, fastestStanding = 0;
  bool standing = stand != man.stateNames.end();
  for (std::size_t i = 0; i < run.time.size(); ++i) {
    const double* com = &man.com[3 * i];
    const GroundPath::Projection here = path.project({com[0], com[1]}, s);
    s = here.s;
    if (run.time[i] > 3.0) worst = std::max(worst, std::abs(here.lateralError));  // after the standing start's first steps
    if (run.time[i] < run.time.back() - 3.0) continue;  // the last 3 s: the stand, the COM nearly still
    standing = standing && man.stateNames[man.state[i]] == "stand";
    fastestStanding = std::max(fastestStanding, std::hypot(man.comVelocity[3 * i], man.comVelocity[3 * i + 1]));
  }
  std::printf("[ track    ] %.1f m along the path, worst lateral error %.2f m (%s); last 3 s %s, fastest %.2f m/s\n", s,
              worst, fell ? "fell" : "no fall", standing ? "standing" : "not standing", fastestStanding);
  EXPECT_FALSE(fell);
  const double curveEnd = 22.4 + M_PI * 37.1 + 2.0;  // the home straight's 22.4 m, the half circle, 2 m more
  EXPECT_GT(s, curveEnd);
  EXPECT_LT(worst, 0.5);
  EXPECT_TRUE(standing);
  EXPECT_LT(fastestStanding, 0.1);
}

// From a standing pose into a run at 3 and at 4 m/s along a straight path: 20 s without a fall,
// mean forward speed over the last 10 s within 3 % of the request, within 0.5 m of the path.
// Also at 3.015 m/s, one of the nudged starts (tools/tune_run/suite.py stand_path_3) that fell at
// 11.3 s, 1.1 m off the path, while the base set steered by turning the heading (docs/running.md
// round 24): the lateral error grew in a 6 s oscillation.
class StandingStart : public ::testing::TestWithParam<double> {};

TEST_P(StandingStart, TwentySecondsFromAStandWithinThreePercent) {
  const double v = GetParam();
  const Shot shot = run_testing::runShot("standing_start_" + std::to_string(std::lround(1000 * v)), 20.0,
                                         "    start: {speed: 0}\n"
                                         "    path: {points: [[0, 0], [200, 0]], stop_at_end: false}\n"
                                         "    choreography:\n      - {time: 0, speed: " + std::to_string(v) + ", ramp: 0}\n");
  bool fell = false;
  const SimRecording run = runOrReport(shot, fell);
  double sum = 0, worst = 0;
  int n = 0;
  for (std::size_t i = 0; i < run.time.size(); ++i) {
    const double* com = &run.actors.at(0).com[3 * i];
    if (run.time[i] >= 10.0) sum += run.actors.at(0).comVelocity[3 * i], ++n;
    worst = std::max(worst, std::abs(com[1]));
  }
  std::printf("[ standing ] %.3f m/s requested: mean %.3f m/s over the last 10 s, worst lateral error %.2f m\n", v,
              n ? sum / n : 0.0, worst);
  ASSERT_GT(n, 0);
  EXPECT_NEAR(sum / n, v, 0.03 * v);
  EXPECT_LT(worst, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Speeds, StandingStart, ::testing::Values(3.0, 3.015, 4.0),
                         [](const auto& info) { return "at_" + std::to_string(std::lround(1000 * info.param)) + "_mm_per_s"; });

// A lateral push of 100 N for 0.2 s at the pelvis while running at 4 m/s: the runner recovers
// and keeps running (no fall, mean speed over the last 4 s within 10 % of the request).
TEST(RunAcceptance, LateralPushWhileRunningAtFourMetresPerSecond) {
  const Shot shot = run_testing::runShot("push_run", 12.0,
                                         "    start: {speed: 4.0}\n"
                                         "    choreography:\n      - {time: 0, speed: 4.0, heading: 0, ramp: 0}\n",
                                         "disturbances:\n"
                                         "  - {actor: man, body: pelvis, start: 5.0, duration: 0.2, force: [0, 100, 0]}\n");
  bool fell = false;
  const SimRecording run = runOrReport(shot, fell);
  double sum = 0, pushed = 0;
  int n = 0;
  for (std::size_t i = 0; i < run.time.size(); ++i) {
    if (run.time[i] >= 8.0) sum += run.actors.at(0).comVelocity[3 * i], ++n;
    if (std::abs(run.time[i] - 5.1) < 1e-6) pushed = run.actors.at(0).disturbanceForce[3 * i + 1];
  }
  EXPECT_NEAR(pushed, 100.0, 1e-9);  // the push was applied, sideways
  ASSERT_GT(n, 0);
  EXPECT_NEAR(sum / n, 4.0, 0.4);
}

}  // namespace
}  // namespace athletics
