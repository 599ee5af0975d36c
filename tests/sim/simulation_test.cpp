// sim/src/simulation.cpp: runSimulation on a 3 s shot (tests/sim/data/push_stand.yaml: the
// woman stands, a 60 N push at the torso for 0.2 s from t = 1.0 s). The recording obeys
// Newton's second law with only gravity, contact and the push acting; runs are deterministic;
// the recording has consistent shapes; a fall stops the stage unless the shot allows it; the
// input hash follows the sim inputs only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>

#include "athletics/errors.hpp"
#include "athletics/sim.hpp"
#include "athletics/sim_cache.hpp"
#include "sim_test_support.hpp"
#include "support/physics_audit.hpp"

namespace athletics {
namespace {

using namespace testing_support;

// The shot, and its recording made once per process (ctest runs each test in its own process,
// so only the tests that need the recording pay for it).
class Simulation : public ::testing::Test {
 protected:
  static const Shot& shot() {
    static const Shot loaded = loadTestShot("push_stand.yaml");
    return loaded;
  }
  static const SimRecording& first() {
    static const SimRecording recording = runTimed(shot());
    return recording;
  }
};

// Newton's second law for the whole body (support/physics_audit.hpp, shared with the sim
// benchmarks): any force other than contact, the push and gravity shows up as a residual.
TEST_F(Simulation, PhysicsAudit) {
  const SimRecording& recording = first();
  const ActorTrack& actor = actorTrack(recording, "woman");
  const physics_audit::NewtonAudit audit = physics_audit::auditNewton(recording, actor);
  std::printf("[ audit    ] worst |m a - F_contact - F_push - m g| = %.3g N (%.3g %% of m g = %.1f N) at t = %.3f s\n",
              audit.worst, 100 * audit.worst / audit.weight, audit.weight, audit.worstTime);
  EXPECT_LT(audit.worst, 0.01 * audit.weight) << "at t = " << audit.worstTime;
  // The ground carries the body weight on average (nothing else holds her up).
  EXPECT_NEAR(audit.meanContactZ, audit.weight, 0.01 * audit.weight);
  EXPECT_TRUE(audit.disturbed);
  EXPECT_EQ(recording.gravity[2], -kGravity);
}

TEST_F(Simulation, DisturbanceChannelFollowsTheShot) {
  const SimRecording& recording = first();
  const ActorTrack& actor = actorTrack(recording, "woman");
  for (std::size_t i = 0; i < recording.time.size(); ++i) {
    const double t = recording.time[i];
    const bool during = t >= 1.0 - 1e-9 && t < 1.2 - 1e-9;
    EXPECT_EQ(row3(actor.disturbanceForce, i)[0], during ? 60.0 : 0.0) << t;
    EXPECT_EQ(row3(actor.disturbanceForce, i)[2], 0.0) << t;
  }
  // The push moved her: the COM picks up forward speed during the push.
  const std::size_t end = sampleAt(recording, 1.2);
  EXPECT_GT(row3(actor.comVelocity, end)[0], 0.02);
}

TEST_F(Simulation, RecordingShapes) {
  const SimRecording& recording = first();
  const std::size_t n = recording.time.size();
  EXPECT_EQ(n, 3u * 240 + 1);
  EXPECT_EQ(recording.sampleRate, 240);
  EXPECT_EQ(recording.shotName, "push_stand");
  EXPECT_EQ(recording.inputHash, simInputHash(shot(), sourceDir()));
  EXPECT_EQ(recording.inputHash.size(), 64u);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(recording.time[i], i / 240.0, 1e-9);
  ASSERT_EQ(recording.actors.size(), 1u);
  const ActorTrack& actor = recording.actors[0];
  EXPECT_EQ(actor.name, "woman");
  EXPECT_EQ(actor.model, "woman");
  EXPECT_EQ(actor.behaviour, "stand");
  EXPECT_GT(actor.mass, 45);
  EXPECT_LT(actor.mass, 55);
  for (const auto* channel : {&actor.com, &actor.comVelocity, &actor.comAcceleration, &actor.angularMomentum,
                              &actor.contactForce, &actor.disturbanceForce})
    EXPECT_EQ(channel->size(), 3 * n);
  EXPECT_EQ(actor.state.size(), n);
  EXPECT_EQ(actor.bodies.size(), 15u);
  for (const BodyTrack& body : actor.bodies) {
    EXPECT_EQ(body.position.size(), 3 * n) << body.name;
    ASSERT_EQ(body.orientation.size(), 4 * n) << body.name;
    for (std::size_t i = 0; i < n; i += 60) {
      const double* q = &body.orientation[4 * i];
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-9) << body.name;
    }
  }
  int dofs = 0;
  for (const JointTrack& joint : actor.joints) {
    EXPECT_EQ(joint.dofNames.size(), static_cast<std::size_t>(joint.dof)) << joint.name;
    EXPECT_EQ(joint.angle.size(), joint.dof * n) << joint.name;
    EXPECT_EQ(joint.desired.size(), joint.dof * n) << joint.name;
    EXPECT_EQ(joint.torque.size(), joint.dof * n) << joint.name;
    dofs += joint.dof;
  }
  EXPECT_EQ(actor.joints.size(), 14u);
  EXPECT_EQ(dofs, 30);
  EXPECT_EQ(actor.contacts.size(), 21u);
  for (const ContactTrack& contact : actor.contacts) {
    EXPECT_EQ(contact.position.size(), 3 * n) << contact.name;
    EXPECT_EQ(contact.force.size(), 3 * n) << contact.name;
    EXPECT_EQ(contact.name.rfind(contact.body, 0), 0u) << contact.name;
  }
  // The per-contact forces add up to the total.
  for (std::size_t i = 0; i < n; i += 24) {
    Row3 sum{};
    for (const ContactTrack& contact : actor.contacts)
      for (int k = 0; k < 3; ++k) sum[k] += contact.force[3 * i + k];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sum[k], actor.contactForce[3 * i + k], 1e-9);
  }
  // State indices are valid; events are sorted, name known states, and explain every change
  // of the state channel.
  ASSERT_FALSE(actor.stateNames.empty());
  for (int32_t s : actor.state) {
    EXPECT_GE(s, 0);
    EXPECT_LT(s, static_cast<int32_t>(actor.stateNames.size()));
  }
  for (std::size_t e = 0; e < actor.events.size(); ++e) {
    if (e > 0) { EXPECT_LE(actor.events[e - 1].time, actor.events[e].time); }
    EXPECT_NE(std::find(actor.stateNames.begin(), actor.stateNames.end(), actor.events[e].from), actor.stateNames.end());
    EXPECT_NE(std::find(actor.stateNames.begin(), actor.stateNames.end(), actor.events[e].to), actor.stateNames.end());
    EXPECT_NE(actor.events[e].from, actor.events[e].to);
    if (e > 0) { EXPECT_EQ(actor.events[e - 1].to, actor.events[e].from); }
    EXPECT_GE(actor.events[e].time, 0);
    EXPECT_LE(actor.events[e].time, recording.time.back() + 1e-9);
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (actor.state[i] == actor.state[i - 1]) continue;
    const StateEvent* last = nullptr;
    for (const StateEvent& event : actor.events)
      if (event.time > recording.time[i - 1] && event.time <= recording.time[i] + 1e-12) last = &event;
    ASSERT_NE(last, nullptr) << "state changed at t = " << recording.time[i] << " without an event";
    EXPECT_EQ(last->to, actor.stateNames[actor.state[i]]);
  }
}

bool sameRecording(const SimRecording& a, const SimRecording& b, std::string& difference) {
  const auto differ = [&](const std::string& what) {
    difference = what;
    return false;
  };
  if (a.time != b.time) return differ("time");
  if (a.inputHash != b.inputHash) return differ("input hash");
  if (a.actors.size() != b.actors.size()) return differ("actor count");
  for (std::size_t k = 0; k < a.actors.size(); ++k) {
    const ActorTrack &x = a.actors[k], &y = b.actors[k];
    if (x.com != y.com || x.comVelocity != y.comVelocity || x.comAcceleration != y.comAcceleration ||
        x.angularMomentum != y.angularMomentum || x.contactForce != y.contactForce || x.disturbanceForce != y.disturbanceForce)
      return differ(x.name + " whole-body channels");
    if (x.state != y.state) return differ(x.name + "/state");
    if (x.events.size() != y.events.size()) return differ(x.name + "/events");
    for (std::size_t e = 0; e < x.events.size(); ++e)
      if (x.events[e].time != y.events[e].time || x.events[e].to != y.events[e].to) return differ(x.name + "/events");
    for (std::size_t i = 0; i < x.bodies.size(); ++i)
      if (x.bodies[i].position != y.bodies[i].position || x.bodies[i].orientation != y.bodies[i].orientation)
        return differ(x.name + "/bodies/" + x.bodies[i].name);
    for (std::size_t i = 0; i < x.joints.size(); ++i)
      if (x.joints[i].angle != y.joints[i].angle || x.joints[i].desired != y.joints[i].desired ||
          x.joints[i].torque != y.joints[i].torque)
        return differ(x.name + "/joints/" + x.joints[i].name);
    for (std::size_t i = 0; i < x.contacts.size(); ++i)
      if (x.contacts[i].position != y.contacts[i].position || x.contacts[i].force != y.contacts[i].force)
        return differ(x.name + "/contacts/" + x.contacts[i].name);
  }
  return true;
}

TEST_F(Simulation, DeterministicRecordingAndCacheBytes) {
  const SimRecording second = runTimed(shot());
  std::string difference;
  EXPECT_TRUE(sameRecording(first(), second, difference)) << "runs differ in " << difference;
  const auto dir = simTempDir("determinism");
  writeSimCache((dir / "a.h5").string(), first());
  writeSimCache((dir / "b.h5").string(), second);
  const std::string a = readText(dir / "a.h5"), b = readText(dir / "b.h5");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "sim caches of two identical runs differ (" << a.size() << " vs " << b.size() << " bytes)";
  // And the file reads back as the recording.
  const SimRecording back = readSimCache((dir / "a.h5").string());
  EXPECT_TRUE(sameRecording(first(), back, difference)) << "read back differs in " << difference;
  std::filesystem::remove_all(dir);
}

// The 60 N push becomes 600 N for 0.3 s: she falls, and the stage says who, when, and in which state.
TEST_F(Simulation, UnwantedFallIsARunError) {
  Shot pushed = shot();
  pushed.disturbances[0].force = {600, 0, 0};
  pushed.disturbances[0].duration = 0.3;
  SimRecording partial;
  SimConfig config = simConfig();
  config.recordingOnFailure = &partial;
  try {
    runSimulation(pushed, config);
    FAIL() << "a 600 N, 0.3 s push did not make her fall";
  } catch (const RunError& error) {
    const std::string message = error.what();
    std::printf("[ fall     ] %s\n", message.c_str());
    EXPECT_NE(message.find("actor 'woman'"), std::string::npos) << message;
    EXPECT_NE(message.find("fell"), std::string::npos) << message;
    EXPECT_NE(message.find("allow_fall"), std::string::npos) << message;
    std::smatch state;
    ASSERT_TRUE(std::regex_search(message, state, std::regex("state '([a-z_]+)'"))) << message;
    EXPECT_NE(std::find(partial.actors.at(0).stateNames.begin(), partial.actors.at(0).stateNames.end(), state[1].str()),
              partial.actors.at(0).stateNames.end());
    std::smatch time;
    ASSERT_TRUE(std::regex_search(message, time, std::regex(R"(t = ([0-9]+\.[0-9]+) s)"))) << message;
    const double t = std::stod(time[1]);
    EXPECT_GT(t, 1.0);
    EXPECT_LT(t, 3.0);
    // What was simulated up to the fall is left for inspection, ending just before it.
    ASSERT_FALSE(partial.time.empty());
    EXPECT_LE(partial.time.back(), t + 1e-9);
    EXPECT_GT(partial.time.back(), t - 2.0 / 240);
    EXPECT_EQ(partial.actors.at(0).com.size(), 3 * partial.time.size());
  }
}

// The same push with allow_fall: true runs to the end; she does end up down (so the fall
// check above is not a false alarm). Sampled at 120 Hz, which the recording follows.
TEST_F(Simulation, AllowedFallRunsToTheEnd) {
  Shot pushed = shot();
  pushed.disturbances[0].force = {600, 0, 0};
  pushed.disturbances[0].duration = 0.3;
  pushed.actors[0].allowFall = true;
  pushed.sim.sampleRate = 120;
  SimRecording recording;
  ASSERT_NO_THROW(recording = runTimed(pushed));
  ASSERT_EQ(recording.time.size(), 3u * 120 + 1);
  EXPECT_EQ(recording.sampleRate, 120);
  EXPECT_NEAR(recording.time[1], 1.0 / 120, 1e-12);
  EXPECT_NEAR(recording.time.back(), 3.0, 1e-9);
  const BodyTrack& pelvis = bodyTrack(recording.actors.at(0), "pelvis");
  EXPECT_EQ(pelvis.position.size(), 3 * recording.time.size());
  const double start = pelvis.position[2], end = pelvis.position[3 * (recording.time.size() - 1) + 2];
  EXPECT_LT(end, 0.5 * start) << "pelvis " << start << " m -> " << end << " m";
  for (double v : recording.actors.at(0).com) ASSERT_TRUE(std::isfinite(v));
}

TEST_F(Simulation, InputHashFollowsTheSimInputsOnly) {
  const std::string base = simInputHash(shot(), sourceDir());
  EXPECT_EQ(base, simInputHash(shot(), sourceDir()));
  {
    Shot camera = shot();
    camera.camera.position = {9, 9, 9};
    camera.camera.fovDeg = 60;
    camera.lights.clear();
    camera.render.samplesPerPixel = 64;
    EXPECT_EQ(simInputHash(camera, sourceDir()), base) << "the camera, lights and render settings are not sim inputs";
  }
  {
    Shot choreography = shot();
    ChoreographyKey bow;
    bow.time = 1.5;
    bow.ramp = 1.0;
    bow.names["pose"] = "bow";
    choreography.actors[0].choreography.push_back(bow);
    EXPECT_NE(simInputHash(choreography, sourceDir()), base);
  }
  {
    Shot ramp = shot();
    ramp.actors[0].choreography[0].ramp = 0.25;
    EXPECT_NE(simInputHash(ramp, sourceDir()), base);
  }
  {
    Shot push = shot();
    push.disturbances[0].force[0] = 61;
    EXPECT_NE(simInputHash(push, sourceDir()), base);
  }
  {
    Shot model = shot();
    model.actors[0].model = "man";
    EXPECT_NE(simInputHash(model, sourceDir()), base);
  }
  {
    Shot rate = shot();
    rate.sim.sampleRate = 120;
    EXPECT_NE(simInputHash(rate, sourceDir()), base);
  }
}

}  // namespace
}  // namespace athletics
