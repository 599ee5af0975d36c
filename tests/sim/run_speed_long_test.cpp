// Acceptance (issue 4 §3): 20 s of running on flat ground at 2.5, 3, 4 and 5 m/s without a
// fall; mean forward speed over the last 10 s within 3 % of the request. Long: ctest -L long.
// These are kept honest: they fail until the runner can do it (docs/running.md says where it
// stands). Round 4 (docs/running.md): 2.5, 3 and 4 m/s pass (2.495, 3.002, 3.998 m/s);
// 5 m/s falls at 7.58 s. The issue asks for any speed in 2.5-5 m/s: BetweenTheTunedSets runs
// speeds between the by_speed sets of run.yaml (3.0, 4.0, 5.0), where the constants are
// interpolated. Before round 18's placement_stance_max, 3.5 / 3.75 / 4.25 m/s ran 3.254 /
// 3.512 / 3.840 m/s, with the speed integral at its limit.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "athletics/errors.hpp"
#include "athletics/sim.hpp"
#include "run_test_shot.hpp"

namespace athletics {
namespace {

class RunSpeed : public ::testing::TestWithParam<double> {};

TEST_P(RunSpeed, TwentySecondsWithoutAFallWithinThreePercent) {
  const double speed = GetParam();
  const Shot shot = run_testing::straightRunShot("run_speed", speed, 20.0, false);
  SimConfig config;
  config.projectRoot = ATHLETICS_SOURCE_DIR;
  SimRecording partial;
  config.recordingOnFailure = &partial;
  SimRecording recording;
  try {
    recording = runSimulation(shot, config);
  } catch (const RunError& error) {
    const double reached = partial.time.empty() ? 0 : partial.time.back();
    FAIL() << speed << " m/s: stopped after " << reached << " s of 20: " << error.what();
  }
  const ActorTrack& man = recording.actors.at(0);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < recording.time.size(); ++i) {
    if (recording.time[i] < 10.0) continue;
    sum += man.comVelocity[3 * i];  // forward = +X
    ++n;
  }
  ASSERT_GT(n, 0);
  const double mean = sum / n;
  std::printf("[ run      ] %.2f m/s requested: mean %.3f m/s over the last 10 s\n", speed, mean);
  EXPECT_NEAR(mean, speed, 0.03 * speed);
}

INSTANTIATE_TEST_SUITE_P(Speeds, RunSpeed, ::testing::Values(2.5, 3.0, 4.0, 5.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "at_" + std::to_string(static_cast<int>(info.param * 10)) + "_dm_per_s";
                         });
INSTANTIATE_TEST_SUITE_P(BetweenTheTunedSets, RunSpeed, ::testing::Values(3.5, 3.75, 4.25),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "at_" + std::to_string(static_cast<int>(info.param * 100 + 0.5)) + "_cm_per_s";
                         });

}  // namespace
}  // namespace athletics
