// The sim cache opens in the tools animators already use: h5py (Debian's python3-h5py) reads
// the header, the channels with their shapes and units, and the events table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "athletics/sim_cache.hpp"
#include "support/test_files.hpp"

namespace athletics {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPython = "/usr/bin/python3";  // Debian's, where python3-h5py installs

std::string runPython(const std::string& script, int& exitCode) {
  const std::string path = (fs::temp_directory_path() / ("h5py_test_" + std::to_string(getpid()) + ".py")).string();
  test_files::writeBytes(path, script);
  const test_files::CommandRun run = test_files::runCommand(std::string(kPython) + " " + path);
  fs::remove(path);
  exitCode = run.exitCode;
  return run.out;
}

TEST(SimCacheH5py, OpensWithH5py) {
  int probe = 0;
  runPython("import h5py\n", probe);
  if (probe != 0) GTEST_SKIP() << "python3-h5py is not installed (debian-packages.txt lists it)";

  SimRecording recording;
  recording.toolVersion = "test";
  recording.shotName = "h5py";
  recording.inputHash = "0123";
  recording.sampleRate = 100;
  ActorTrack actor;
  actor.name = "anna";
  actor.model = "woman";
  actor.behaviour = "stand";
  actor.mass = 50;
  actor.stateNames = {"balance", "recover"};
  actor.events = {{0.02, "balance", "recover"}};
  actor.joints = {{"knee_l", 1, {"knee_l_pitch"}, {}, {}, {}}};
  actor.bodies = {{"pelvis", {}, {}}};
  for (int i = 0; i < 5; ++i) {
    recording.time.push_back(0.01 * i);
    for (auto* channel : {&actor.com, &actor.comVelocity, &actor.comAcceleration, &actor.angularMomentum,
                          &actor.contactForce, &actor.disturbanceForce, &actor.bodies[0].position})
      channel->insert(channel->end(), {0.1 * i, 0.0, 0.9});
    actor.bodies[0].orientation.insert(actor.bodies[0].orientation.end(), {1.0, 0.0, 0.0, 0.0});
    actor.state.push_back(i < 2 ? 0 : 1);
    actor.joints[0].angle.push_back(0.1 * i);
    actor.joints[0].desired.push_back(0.1);
    actor.joints[0].torque.push_back(-2.0 * i);
  }
  recording.actors.push_back(actor);
  const std::string cache = (fs::temp_directory_path() / ("h5py_test_" + std::to_string(getpid()) + ".h5")).string();
  writeSimCache(cache, recording);

  int exitCode = 0;
  const std::string out = runPython(
      "import h5py\n"
      "f = h5py.File('" + cache + "', 'r')\n"
      "a = f['actors/anna']\n"
      "print(int(f.attrs['format_version']), f['time'].shape, a['com'].shape, a['bodies/pelvis/orientation'].shape)\n"
      "units = a['com'].attrs['units']\n"
      "print(units.decode() if isinstance(units, bytes) else units, float(a.attrs['mass']))\n"
      "print(a['joints/knee_l/torque'][4, 0], a['events'][0]['to'].decode())\n",
      exitCode);
  fs::remove(cache);
  ASSERT_EQ(exitCode, 0) << out;
  EXPECT_NE(out.find(std::to_string(kSimCacheFormatVersion) + " (5,) (5, 3) (5, 4)"), std::string::npos) << out;
  EXPECT_NE(out.find("m 50.0"), std::string::npos) << out;
  EXPECT_NE(out.find("-8.0 recover"), std::string::npos) << out;
}

}  // namespace
}  // namespace athletics
