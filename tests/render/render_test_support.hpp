// Shared by the render tests: a tiny shot and a synthetic sim cache of it (no simulation).
// The woman stands in her reference pose and glides +X at `speed` m/s, so every body's
// X_GB is a pure translation by its body-frame origin plus the glide.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "athletics/shot.hpp"
#include "athletics/sim_cache.hpp"
#include "model_asset.hpp"

namespace athletics::testing_support {

inline std::string renderTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("render_test_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline Shot tinyShot() {
  Shot shot;
  shot.file = "tests/render/tiny.yaml";
  shot.name = "tiny";
  shot.firstFrame = 11;
  shot.lastFrame = 13;
  shot.fps = 24;
  Actor actor;
  actor.name = "ann";
  actor.model = "woman";
  actor.behaviour = "stand";
  shot.actors = {actor};
  shot.camera.position = {3.0, -2.0, 1.2};
  shot.camera.target = {0, 0, 0.9};
  shot.camera.fovDeg = 40;
  Light sun;
  sun.direction = {-0.6, -0.3, -1};
  sun.intensity = 3;
  Light sky;
  sky.type = "sky";
  sky.color = {0.6, 0.7, 1.0};
  sky.intensity = 0.5;
  shot.lights = {sun, sky};
  shot.render.width = 48;
  shot.render.height = 32;
  shot.render.samplesPerPixel = 4;
  shot.render.maxBounces = 1;
  return shot;
}

inline SimRecording glidingRecording(const Shot& shot, double speed = 0.5) {
  const render::ModelAsset model = render::loadModelAsset(ATHLETICS_SOURCE_DIR, "woman");
  SimRecording rec;
  rec.toolVersion = "test";
  rec.shotName = shot.name;
  rec.inputHash = std::string(64, 'b');
  rec.sampleRate = 240;
  const size_t n = size_t(shot.duration() * rec.sampleRate) + 1;
  for (size_t i = 0; i < n; ++i) rec.time.push_back(double(i) / rec.sampleRate);
  ActorTrack actor;
  actor.name = shot.actors[0].name;
  actor.model = "woman";
  actor.behaviour = "stand";
  actor.mass = 50;
  actor.stateNames = {"stand"};
  actor.state.assign(n, 0);
  for (auto* channel : {&actor.com, &actor.comVelocity, &actor.angularMomentum, &actor.contactForce,
                        &actor.disturbanceForce, &actor.comAcceleration})
    channel->assign(3 * n, 0);
  for (size_t i = 0; i < n; ++i) {
    actor.com[3 * i] = speed * rec.time[i];
    actor.com[3 * i + 2] = 0.95;
  }
  for (const render::SegmentAsset& segment : model.segments) {
    BodyTrack body;
    body.name = segment.name;
    for (size_t i = 0; i < n; ++i) {
      body.position.insert(body.position.end(), {segment.originInModel[0] + speed * rec.time[i],
                                                 segment.originInModel[1], segment.originInModel[2]});
      body.orientation.insert(body.orientation.end(), {1, 0, 0, 0});
    }
    actor.bodies.push_back(body);
  }
  rec.actors = {actor};
  return rec;
}

}  // namespace athletics::testing_support
