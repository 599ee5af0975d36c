#include "camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "athletics/errors.hpp"

namespace athletics::render {
namespace {

TEST(Camera, CatmullRomPassesThroughItsPointsAtEvenParameters) {
  const std::vector<D3> path{{0, 0, 1}, {2, 1, 1}, {4, 0, 2}, {6, -1, 1}};
  for (int i = 0; i < 4; ++i) {
    const D3 p = catmullRom(path, i / 3.0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], path[i][k], 1e-12);
  }
  // Collinear evenly spaced points: between inner points the spline is the straight line at
  // constant speed (the repeated end points slow it only in the first and last segments).
  const std::vector<D3> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_NEAR(catmullRom(line, 0.5)[0], 1.5, 1e-12);
  EXPECT_NEAR(catmullRom(line, 0.4)[0], 1.2, 1e-12);
}

TEST(Camera, FollowFilterMatchesTheExponentialResponseToAStep) {
  std::vector<double> time, track;
  for (int i = 0; i <= 2400; ++i) {
    time.push_back(i / 240.0);
    track.insert(track.end(), {i == 0 ? 0.0 : 1.0, 0, 0});  // a (nearly) step to x = 1
  }
  const double tau = 0.5;
  const std::vector<double> f = smoothTrack(time, track, tau);
  EXPECT_EQ(f[0], 0);
  // After the first sample's ramp, f(t) ≈ 1 − e^(−t/τ) (the ramp costs < one sample).
  for (int i : {240, 480, 1200}) EXPECT_NEAR(f[3 * i], 1 - std::exp(-time[i] / tau), 3e-3) << time[i];
  // τ = 0: no smoothing.
  EXPECT_EQ(smoothTrack(time, track, 0)[3 * 5], 1.0);
}

TEST(Camera, TrackingFollowsTheActorsComWithItsOffsetDeterministically) {
  Shot shot;
  shot.firstFrame = 1;
  shot.lastFrame = 48;
  shot.camera.type = "tracking";
  shot.camera.actor = "ann";
  shot.camera.offset = {4, -4, 0.5};
  shot.camera.smoothing = 0.2;
  SimRecording rec;
  ActorTrack actor;
  actor.name = "ann";
  for (int i = 0; i <= 480; ++i) {
    rec.time.push_back(i / 240.0);
    actor.com.insert(actor.com.end(), {3.0 * i / 240.0, 0, 1});  // 3 m/s along +X
  }
  rec.actors = {actor};
  const CameraPath path(shot, rec, "sim.h5");
  // At constant speed the filter lags by v·τ once settled.
  const CameraPose pose = path.at(1.5);
  EXPECT_NEAR(pose.target[0], 3 * 1.5 - 3 * 0.2, 1e-3);
  EXPECT_NEAR(pose.target[2], 1, 1e-12);
  EXPECT_NEAR(pose.position[0] - pose.target[0], 4, 1e-12);
  EXPECT_NEAR(pose.position[1], -4, 1e-12);
  // Between samples the pose continues smoothly and is the same however often it is asked.
  const CameraPose between = path.at(1.5 + 0.5 / 240);
  EXPECT_GT(between.target[0], pose.target[0]);
  EXPECT_EQ(CameraPath(shot, rec, "sim.h5").at(1.5 + 0.5 / 240).target, between.target);

  shot.camera.actor = "bob";
  EXPECT_THROW(CameraPath(shot, rec, "sim.h5"), InputError);
}

TEST(Camera, DollyRunsItsPathOverTheShotLookingAtTheTarget) {
  Shot shot;
  shot.firstFrame = 1;
  shot.lastFrame = 24;  // 1 s
  shot.camera.type = "dolly";
  shot.camera.path = {{0, -5, 1}, {5, -5, 1}};
  shot.camera.target = {2, 0, 1};
  const CameraPath path(shot, SimRecording{}, "sim.h5");
  EXPECT_NEAR(path.at(0).position[0], 0, 1e-12);
  EXPECT_NEAR(path.at(0.5).position[0], 2.5, 1e-12);
  EXPECT_NEAR(path.at(1.0).position[0], 5, 1e-12);
  EXPECT_EQ(path.at(0.3).target, (D3{2, 0, 1}));
}

TEST(Camera, LensCentreRayLooksAtTheTargetAndFovSpansTheImage) {
  CameraPose pose;
  pose.position = {0, -5, 1};
  pose.target = {0, 0, 1};
  pose.fovRad = M_PI / 2;  // 90°: the top edge is 45° up
  const Lens lens(pose, 200, 100);
  V3 o, d;
  lens.ray(100, 50, 0.5f, 0.5f, o, d);
  EXPECT_NEAR(d.y, 1, 1e-6);
  lens.ray(100, 0, 0.5f, 0.5f, o, d);
  EXPECT_NEAR(d.z, std::sqrt(0.5), 1e-6);
  // Thin lens: rays from different lens points meet on the focus plane (the target's).
  pose.aperture = 0.1;
  const Lens thin(pose, 200, 100);
  V3 o1, d1, o2, d2;
  thin.ray(130, 40, 0.1f, 0.2f, o1, d1);
  thin.ray(130, 40, 0.9f, 0.7f, o2, d2);
  const V3 p1 = o1 + d1 * ((5 - (o1.y + 5)) / d1.y), p2 = o2 + d2 * ((5 - (o2.y + 5)) / d2.y);
  EXPECT_NEAR(length(p1 - p2), 0, 1e-5);
  EXPECT_GT(length(o1 - o2), 0.01);
}

}  // namespace
}  // namespace athletics::render
