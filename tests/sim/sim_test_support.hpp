// Shared by the sim tests: the shots under tests/sim/data, temporary folders, and reading
// [n,3] channels of a recording.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "athletics/shot.hpp"
#include "athletics/sim.hpp"
#include "athletics/sim_cache.hpp"

namespace athletics::testing_support {

constexpr double kGravity = 9.80665;  // m/s², what the sim stage applies (-Z)

inline std::string sourceDir() { return ATHLETICS_SOURCE_DIR; }
inline std::string simTestData(const std::string& file) { return sourceDir() + "/tests/sim/data/" + file; }

// A fresh, empty folder for this test process.
inline std::filesystem::path simTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("athletics_sim_test_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A shot of tests/sim/data, or of shots/, loaded with the real project root.
inline Shot loadTestShot(const std::string& file) { return loadShot(simTestData(file), sourceDir()); }
inline Shot loadProjectShot(const std::string& file) { return loadShot(sourceDir() + "/shots/" + file, sourceDir()); }

inline SimConfig simConfig() {
  SimConfig config;
  config.projectRoot = sourceDir();
  return config;
}

// Runs a shot and says how long it took (wall clock, s), so the report can quote it.
inline SimRecording runTimed(const Shot& shot, double* seconds = nullptr) {
  const auto begin = std::chrono::steady_clock::now();
  SimRecording recording = runSimulation(shot, simConfig());
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (seconds) *seconds = elapsed;
  std::printf("[ sim      ] %s: %.1f s simulated in %.2f s\n", shot.name.c_str(), shot.duration(), elapsed);
  return recording;
}

using Row3 = std::array<double, 3>;
// Row i of an [n,3] channel.
inline Row3 row3(const std::vector<double>& channel, std::size_t i) {
  return {channel[3 * i], channel[3 * i + 1], channel[3 * i + 2]};
}
inline double norm3(const Row3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

inline const ActorTrack& actorTrack(const SimRecording& recording, const std::string& name) {
  for (const ActorTrack& actor : recording.actors)
    if (actor.name == name) return actor;
  throw std::runtime_error("no actor '" + name + "' in the recording");
}

inline const BodyTrack& bodyTrack(const ActorTrack& actor, const std::string& name) {
  for (const BodyTrack& body : actor.bodies)
    if (body.name == name) return body;
  throw std::runtime_error("no body '" + name + "' in the recording");
}

// Index of the first sample at or after time t.
inline std::size_t sampleAt(const SimRecording& recording, double t) {
  std::size_t i = 0;
  while (i < recording.time.size() && recording.time[i] < t - 1e-9) ++i;
  return i;
}

}  // namespace athletics::testing_support
