#include "animation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "athletics/errors.hpp"

namespace athletics::render {
namespace {

Quat aboutZ(double angle) { return {std::cos(angle / 2), 0, 0, std::sin(angle / 2)}; }

TEST(Animation, SlerpTurnsAtConstantRateAlongTheShorterArc) {
  const Quat a = aboutZ(0.2), b = aboutZ(1.4);
  for (double s : {0.0, 0.25, 0.5, 1.0}) {
    const Quat q = slerp(a, b, s), expected = aboutZ(0.2 + 1.2 * s);
    EXPECT_NEAR(q.w, expected.w, 1e-12);
    EXPECT_NEAR(q.z, expected.z, 1e-12);
  }
  // −b is the same rotation: slerp must not take the long way round.
  const Quat negated{-b.w, -b.x, -b.y, -b.z};
  const Quat q = slerp(a, negated, 0.5), expected = aboutZ(0.8);
  EXPECT_NEAR(std::abs(q.w * expected.w + q.z * expected.z), 1, 1e-12);
  // Nearly equal inputs take the normalised-lerp branch and stay unit.
  const Quat near = slerp(a, aboutZ(0.2 + 1e-9), 0.5);
  EXPECT_NEAR(near.w * near.w + near.z * near.z, 1, 1e-12);
}

TEST(Animation, BodyPoseInterpolatesBetweenSamplesAndClampsAtTheEnds) {
  const std::vector<double> time{0, 0.1, 0.2};
  BodyTrack body;
  body.position = {0, 0, 1, 1, 0, 1, 3, 0, 1};
  for (double angle : {0.0, 0.5, 1.0}) {
    const Quat q = aboutZ(angle);
    body.orientation.insert(body.orientation.end(), {q.w, q.x, q.y, q.z});
  }
  const Rigid mid = bodyPose(body, locate(time, 0.15));
  EXPECT_NEAR(mid.translation[0], 2, 1e-12);
  EXPECT_NEAR(mid.rotation.z, aboutZ(0.75).z, 1e-12);
  EXPECT_NEAR(bodyPose(body, locate(time, 0.5)).translation[0], 3, 1e-12);
  EXPECT_NEAR(bodyPose(body, locate(time, -1)).translation[0], 0, 1e-12);
  // A vertex v in the body frame lands at R v + p.
  const D3 v = mid.apply({1, 0, 0});
  EXPECT_NEAR(v[0], 2 + std::cos(0.75), 1e-12);
  EXPECT_NEAR(v[1], std::sin(0.75), 1e-12);
}

TEST(Animation, ValidationRejectsNonFiniteAndNonUnitTransforms) {
  SimRecording rec;
  rec.time = {0, 0.5};
  ActorTrack actor;
  actor.name = "ann";
  actor.com.assign(6, 0);
  actor.bodies = {{"torso", {0, 0, 1, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0}}};
  rec.actors = {actor};
  EXPECT_NO_THROW(validateRecording(rec, "c.h5"));
  rec.actors[0].bodies[0].position[4] = std::numeric_limits<double>::infinity();
  try {
    validateRecording(rec, "c.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("actors/ann/bodies/torso: non-finite transform at t = 0.5000"), std::string::npos)
        << e.what();
  }
  rec.actors[0].bodies[0].position[4] = 0;
  rec.actors[0].bodies[0].orientation[4] = 2;
  EXPECT_THROW(validateRecording(rec, "c.h5"), InputError);
  rec.time.clear();
  EXPECT_THROW(validateRecording(rec, "c.h5"), InputError);
}

}  // namespace
}  // namespace athletics::render
