// sim/src/stand/stand_controller.cpp, judged by what it must achieve (the stand issue):
// "balance holds for 10 s and survives the push"; "recovers from a scripted push of at least
// 60 N for 0.2 s at the torso without stepping". Each shot runs once per test suite.
#include "stand/stand_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "controller/body_state.hpp"
#include "sim_test_support.hpp"

namespace athletics::sim {
namespace {

using namespace testing_support;

// A foot contact within this height of the ground belongs to the support polygon. A push makes
// the heels rise a few mm while she rocks on her forefeet (measured: 7.9 mm for 0.7 s after the
// 60 N push); that is ankle strategy, not a step, so the polygon keeps the whole foot.
constexpr double kSupportHeight = 0.015;  // m
constexpr double kStillSpeed = 0.05;     // m/s: COM speed that counts as recovered
constexpr double kRecoveryLimit = 1.5;   // s after the push starts
constexpr double kMaxFootDrift = 0.01;   // m: feet whose ground contacts slid less than this did not step

struct ShotRun {
  Shot shot;
  SimRecording recording;
  std::string error;  // a RunError (a fall), empty if it ran to the end
  double seconds = 0;
};

// Each shot simulated once for the whole test program.
const ShotRun& runOnce(const std::string& key, Shot (*make)()) {
  static std::map<std::string, ShotRun> runs;
  auto found = runs.find(key);
  if (found != runs.end()) return found->second;
  ShotRun& run = runs[key];
  run.shot = make();
  try {
    run.recording = runTimed(run.shot, &run.seconds);
  } catch (const RunError& error) {
    run.error = error.what();
  }
  // ATHLETICS_SIM_TEST_DUMP=DIR leaves DIR/SHOT.h5 for `athletics inspect`.
  if (const char* dump = std::getenv("ATHLETICS_SIM_TEST_DUMP"); dump && run.error.empty())
    writeSimCache(std::string(dump) + "/" + run.shot.name + ".h5", run.recording);
  return run;
}

const ShotRun& standShot() {
  return runOnce("stand", [] { return loadProjectShot("stand.yaml"); });
}
const ShotRun& quietShot() {
  return runOnce("quiet", [] { return loadTestShot("quiet_stand.yaml"); });
}
const ShotRun& gesturesShot() {
  return runOnce("gestures", [] { return loadTestShot("gestures_stand.yaml"); });
}
const ShotRun& manShot() {
  return runOnce("man", [] { return loadTestShot("man_stand.yaml"); });
}

// The smallest distance (m) by which the COM's ground projection is inside the polygon of the
// foot contacts within kSupportHeight of the ground, over all samples; and when.
struct SupportMargin {
  double min = SimTK::Infinity;
  double at = 0;
  std::size_t samplesWithoutSupport = 0;
};
SupportMargin supportMargin(const SimRecording& recording, const ActorTrack& actor, double from = 0) {
  SupportMargin margin;
  for (std::size_t i = sampleAt(recording, from); i < recording.time.size(); ++i) {
    std::vector<SimTK::Vec2> points;
    for (const ContactTrack& contact : actor.contacts) {
      if (contact.body.rfind("foot_", 0) != 0 && contact.body.rfind("toes_", 0) != 0) continue;
      if (contact.position[3 * i + 2] < kSupportHeight) points.emplace_back(contact.position[3 * i], contact.position[3 * i + 1]);
    }
    if (points.empty()) {
      ++margin.samplesWithoutSupport;
      continue;
    }
    const double d = convexHull(points).signedDistance(SimTK::Vec2(actor.com[3 * i], actor.com[3 * i + 1]));
    if (d < margin.min) margin.min = d, margin.at = recording.time[i];
  }
  return margin;
}

// The largest horizontal distance (m) any foot contact point slid or stepped from where it was
// at `from` (s). Contact points, not the ankle: a heel that rises while the forefoot stays put
// moves the ankle up but is not a step.
double footDrift(const SimRecording& recording, const ActorTrack& actor, double from = 0, std::string* which = nullptr) {
  double worst = 0;
  const std::size_t first = sampleAt(recording, from);
  for (const ContactTrack& contact : actor.contacts) {
    if (contact.body.rfind("foot_", 0) != 0 && contact.body.rfind("toes_", 0) != 0) continue;
    const Row3 start = row3(contact.position, first);
    for (std::size_t i = first; 3 * i < contact.position.size(); ++i) {
      const Row3 p = row3(contact.position, i);
      const double d = std::hypot(p[0] - start[0], p[1] - start[1]);
      if (d > worst) {
        worst = d;
        if (which) *which = contact.name;
      }
    }
  }
  return worst;
}

double maxComSpeed(const SimRecording& recording, const ActorTrack& actor, double from, double to) {
  double worst = 0;
  for (std::size_t i = 0; i < recording.time.size(); ++i)
    if (recording.time[i] >= from && recording.time[i] <= to) worst = std::max(worst, norm3(row3(actor.comVelocity, i)));
  return worst;
}

// Every shot starts with the feet pressed into the compliant ground until they carry the body's
// weight (makeInitialState). The requirements are checked over the whole run; the same
// checks from kSettled on would tell a start-up transient apart from the controller.
constexpr double kSettled = 0.5;  // s

void expectStoodWithoutStepping(const ShotRun& run, const std::string& actorName) {
  ASSERT_TRUE(run.error.empty()) << run.shot.name << ": " << run.error;
  const ActorTrack& actor = actorTrack(run.recording, actorName);
  ASSERT_EQ(run.recording.time.size(), static_cast<std::size_t>(run.shot.duration() * 240 + 1.5));
  const SupportMargin margin = supportMargin(run.recording, actor);
  const SupportMargin settledMargin = supportMargin(run.recording, actor, kSettled);
  std::string foot, settledFoot;
  const double drift = footDrift(run.recording, actor, 0, &foot);
  const double settledDrift = footDrift(run.recording, actor, kSettled, &settledFoot);
  std::printf("[ stand    ] %s: min support margin %.1f mm at t = %.3f s (%zu samples unsupported); from %.1f s: %.1f mm at "
              "t = %.3f s\n",
              run.shot.name.c_str(), 1000 * margin.min, margin.at, margin.samplesWithoutSupport, kSettled,
              1000 * settledMargin.min, settledMargin.at);
  std::printf("[ stand    ] %s: foot drift %.2f mm (%s); from %.1f s: %.2f mm (%s); max COM speed %.3f m/s, from %.1f s %.3f m/s\n",
              run.shot.name.c_str(), 1000 * drift, foot.c_str(), kSettled, 1000 * settledDrift, settledFoot.c_str(),
              maxComSpeed(run.recording, actor, 0, run.shot.duration()), kSettled,
              maxComSpeed(run.recording, actor, kSettled, run.shot.duration()));
  EXPECT_EQ(margin.samplesWithoutSupport, 0u) << "samples with no foot contact within " << kSupportHeight << " m of the ground";
  EXPECT_GT(margin.min, 0.0) << "the COM left the support polygon at t = " << margin.at << " s";
  EXPECT_LT(drift, kMaxFootDrift) << foot << " moved";
  EXPECT_EQ(settledMargin.samplesWithoutSupport, 0u);
  EXPECT_GT(settledMargin.min, 0.0) << "after settling, the COM left the support polygon at t = " << settledMargin.at << " s";
  EXPECT_LT(settledDrift, kMaxFootDrift) << settledFoot << " moved after settling";
  // Upright at the end: the pelvis within 5 cm of its starting height.
  const BodyTrack& pelvis = bodyTrack(actor, "pelvis");
  const std::size_t last = run.recording.time.size() - 1;
  EXPECT_NEAR(row3(pelvis.position, last)[2], row3(pelvis.position, 0)[2], 0.05);
}

// shots/stand.yaml: raise arms, bow, straighten, then a 60 N push at the torso for 0.2 s at 8.5 s.
TEST(StandController, StandShotRunsWithoutAFall) {
  const ShotRun& run = standShot();
  ASSERT_TRUE(run.error.empty()) << run.error;
  EXPECT_NEAR(run.recording.time.back(), 10.0, 1e-9);
}

TEST(StandController, StandShotComStaysOverTheFeetAndTheFeetStay) {
  expectStoodWithoutStepping(standShot(), "woman");
}

TEST(StandController, StandShotPlaysTheChoreography) {
  const ShotRun& run = standShot();
  ASSERT_TRUE(run.error.empty()) << run.error;
  const ActorTrack& actor = actorTrack(run.recording, "woman");
  const auto angle = [&](const std::string& joint, int dof, double t) {
    for (const JointTrack& track : actor.joints)
      if (track.name == joint) return track.angle[sampleAt(run.recording, t) * track.dof + dof];
    ADD_FAILURE() << "no joint " << joint;
    return 0.0;
  };
  // Arms raised (shoulder pitch −165°) around t = 2.5 s, a bow (waist pitch 40°) around 6 s.
  EXPECT_LT(angle("shoulder_l", 0, 2.6), -2.4) << "arms not raised";
  EXPECT_GT(angle("shoulder_l", 0, 4.5), -0.5) << "arms not lowered";
  EXPECT_GT(angle("waist", 1, 6.0), 0.5) << "no bow";
  EXPECT_LT(angle("waist", 1, 8.2), 0.15) << "not straightened";
  EXPECT_FALSE(actor.events.empty());
}

TEST(StandController, StandShotRecoversFromThePushWithoutStepping) {
  const ShotRun& run = standShot();
  ASSERT_TRUE(run.error.empty()) << run.error;
  const ActorTrack& actor = actorTrack(run.recording, "woman");
  ASSERT_EQ(run.shot.disturbances.size(), 1u);
  const Disturbance& push = run.shot.disturbances[0];
  // The minimum push.
  ASSERT_GE(std::abs(push.force[0]), 60.0);
  ASSERT_GE(push.duration, 0.2);
  const double pushEnd = push.start + push.duration;
  const double before = maxComSpeed(run.recording, actor, push.start - 0.5, push.start);
  const double peak = maxComSpeed(run.recording, actor, push.start, run.shot.duration());
  // Recovered: the first time after the push from which the COM speed stays below kStillSpeed.
  double recovered = SimTK::Infinity;
  for (std::size_t i = run.recording.time.size(); i-- > 0;) {
    if (run.recording.time[i] < pushEnd) break;
    if (norm3(row3(actor.comVelocity, i)) >= kStillSpeed) break;
    recovered = run.recording.time[i];
  }
  std::printf("[ push     ] COM speed before %.3f m/s, peak %.3f m/s; below %.2f m/s from t = %.3f s (%.3f s after the push started)\n",
              before, peak, kStillSpeed, recovered, recovered - push.start);
  EXPECT_GT(peak, 0.05) << "the push had no visible effect";
  EXPECT_LE(recovered - push.start, kRecoveryLimit) << "COM speed still above " << kStillSpeed << " m/s";
  // Without stepping: no foot moved from where it stood when pushed (the whole run is checked
  // above), and neither foot was unloaded.
  EXPECT_LT(footDrift(run.recording, actor, push.start), kMaxFootDrift);
  for (const char* foot : {"foot_l", "foot_r"}) {
    double least = SimTK::Infinity;
    for (std::size_t i = sampleAt(run.recording, push.start); i < run.recording.time.size(); ++i) {
      double load = 0;
      for (const ContactTrack& contact : actor.contacts)
        if (contact.body == foot) load += contact.force[3 * i + 2];
      least = std::min(least, load);
    }
    EXPECT_GT(least, 20.0) << foot << " was unloaded after the push (a step?)";
  }
}

// 10 s with no choreography and no push.
TEST(StandController, QuietStandingHoldsForTenSeconds) {
  const ShotRun& run = quietShot();
  EXPECT_NEAR(run.shot.duration(), 10.0, 1e-12);
  EXPECT_TRUE(run.shot.disturbances.empty());
  expectStoodWithoutStepping(run, "woman");
  if (!run.error.empty()) return;
  const ActorTrack& actor = actorTrack(run.recording, "woman");
  // Quiet: the COM hardly moves after the first second of settling.
  const double speed = maxComSpeed(run.recording, actor, 1.0, 10.0);
  const Row3 start = row3(actor.com, sampleAt(run.recording, 1.0));
  const Row3 end = row3(actor.com, run.recording.time.size() - 1);
  const double wander = std::hypot(end[0] - start[0], end[1] - start[1]);
  std::printf("[ quiet    ] max COM speed after 1 s %.4f m/s; COM wander 1-10 s %.1f mm\n", speed, 1000 * wander);
  EXPECT_LT(speed, kStillSpeed);
  EXPECT_LT(wander, 0.03);
  // The controller's own view, as the cache records it (actors/woman/controller/): the capture
  // point stays inside the feet, and the COM near its target over them.
  const auto signal = [&](const std::string& name) -> const SignalTrack* {
    for (const SignalTrack& track : actor.signals)
      if (track.name == name) return &track;
    ADD_FAILURE() << "no controller signal '" << name << "'";
    return nullptr;
  };
  const SignalTrack *margin = signal("capture_margin"), *forward = signal("com_error_forward");
  ASSERT_TRUE(margin && forward);
  EXPECT_EQ(margin->units, "m");
  double leastMargin = SimTK::Infinity, largestError = 0;
  for (std::size_t i = sampleAt(run.recording, 1.0); i < run.recording.time.size(); ++i) {
    leastMargin = std::min(leastMargin, margin->values[i]);
    largestError = std::max(largestError, std::abs(forward->values[i]));
  }
  EXPECT_GT(leastMargin, 0.0);
  EXPECT_LT(largestError, 0.03);
}

TEST(StandController, TheManStandsFiveSeconds) {
  const ShotRun& run = manShot();
  EXPECT_NEAR(run.shot.duration(), 5.0, 1e-12);
  expectStoodWithoutStepping(run, "man");
}

// Bend forward and arms thrown back, then 40 N pushes from the front and from the side.
TEST(StandController, OtherGesturesAndPushesFromTheFrontAndSide) {
  const ShotRun& run = gesturesShot();
  expectStoodWithoutStepping(run, "woman");
  const ActorTrack& actor = actorTrack(run.recording, "woman");
  ASSERT_EQ(run.shot.disturbances.size(), 2u);
  const Disturbance& fromFront = run.shot.disturbances[0];
  const Disturbance& fromSide = run.shot.disturbances[1];
  // From the side: settled again (COM speed below kStillSpeed for good) within 2.5 s.
  constexpr double kSlowRecoveryLimit = 2.5;  // s
  double recovered = SimTK::Infinity;
  for (std::size_t i = run.recording.time.size(); i-- > 0;) {
    if (run.recording.time[i] < fromSide.start + fromSide.duration) break;
    if (norm3(row3(actor.comVelocity, i)) >= kStillSpeed) break;
    recovered = run.recording.time[i];
  }
  // From the front: she rocks heel-to-toe afterwards (a limit cycle of the saturated heel-side
  // ankle bound); it must stay bounded and die out before the next push.
  const double sway = maxComSpeed(run.recording, actor, fromFront.start + 1.0, fromSide.start);
  std::printf("[ push     ] 40 N from the front: COM speed after 1 s at most %.3f m/s; 40 N from the side: below %.2f m/s "
              "%.3f s after it started\n",
              sway, kStillSpeed, recovered - fromSide.start);
  EXPECT_LT(sway, 0.15);
  EXPECT_LE(recovered - fromSide.start, kSlowRecoveryLimit);
}

}  // namespace
}  // namespace athletics::sim
