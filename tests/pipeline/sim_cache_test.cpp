#include "athletics/sim_cache.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "athletics/errors.hpp"
#include "support/test_files.hpp"

namespace athletics {
namespace {

namespace fs = std::filesystem;

std::vector<double> ramp(size_t count, double start) {
  std::vector<double> values(count);
  for (size_t i = 0; i < count; ++i) values[i] = start + 0.25 * double(i);
  return values;
}

JointTrack joint(const std::string& name, std::vector<std::string> dofNames, size_t n, double start) {
  JointTrack track;
  track.name = name;
  track.dof = int(dofNames.size());
  track.dofNames = std::move(dofNames);
  track.angle = ramp(n * track.dofNames.size(), start);
  track.desired = ramp(n * track.dofNames.size(), start + 1);
  track.torque = ramp(n * track.dofNames.size(), start + 2);
  return track;
}

ActorTrack actor(const std::string& name, size_t n, double start) {
  ActorTrack track;
  track.name = name;
  track.model = "adult_" + name;
  track.behaviour = "run";
  track.mass = 61.5 + start;
  track.com = ramp(3 * n, start);
  track.comVelocity = ramp(3 * n, start + 1);
  track.comAcceleration = ramp(3 * n, start + 2);
  track.angularMomentum = ramp(3 * n, start + 3);
  track.contactForce = ramp(3 * n, start + 4);
  track.disturbanceForce = ramp(3 * n, start + 5);
  track.stateNames = {"stand", "flight", "stance_left"};
  for (size_t i = 0; i < n; ++i) track.state.push_back(int32_t(i * 3 / std::max<size_t>(n, 1)));
  track.events = {{0.5, "stand", "flight"}, {1.25, "flight", "stance_left"}};
  track.bodies = {{"pelvis", ramp(3 * n, start + 6), ramp(4 * n, start + 7)},
                  {"thigh_l", ramp(3 * n, start + 8), ramp(4 * n, start + 9)}};
  track.joints = {joint("knee_l", {"knee_l"}, n, start + 10),
                  joint("hip_l", {"hip_l_roll", "hip_l_pitch", "hip_l_yaw"}, n, start + 11)};
  // Contact names hold a slash; they are stored as nested groups.
  track.contacts = {{"foot_l/heel", "foot_l", ramp(3 * n, start + 12), ramp(3 * n, start + 13)},
                    {"foot_l/toe", "foot_l", ramp(3 * n, start + 14), ramp(3 * n, start + 15)},
                    {"hand_r", "hand_r", ramp(3 * n, start + 16), ramp(3 * n, start + 17)}};
  return track;
}

SimRecording recording(size_t n) {
  SimRecording rec;
  rec.toolVersion = "0.1.0";
  rec.shotName = "relay";
  rec.inputHash = std::string(64, 'a');
  rec.sampleRate = 240;
  rec.time = ramp(n, 0);
  rec.actors = {actor("anna", n, 0), actor("ben", n, 100)};
  // The events of the second actor use longer names than the first: string widths differ.
  rec.actors[1].events = {{0.75, "stand", "balance_recovery"}};
  // Controller signals on the first actor only (a behaviour may record none).
  rec.actors[0].signals = {{"desired_speed", "m/s", "the speed aimed for", ramp(n, 20)},
                           {"active_leg", "1", "0 left, 1 right", ramp(n, 21)},
                           {"undescribed", "1", "", ramp(n, 22)}};  // no description attribute
  return rec;
}

std::string tempDir() { return test_files::freshTempDir("sim_cache_test"); }
using test_files::readBytes;
using test_files::writeBytes;

void expectSameTracks(const SimRecording& a, const SimRecording& b) {
  const std::vector<SimChannel> left = listSimChannels(a), right = listSimChannels(b);
  ASSERT_EQ(left.size(), right.size());
  for (size_t c = 0; c < left.size(); ++c) {
    EXPECT_EQ(left[c].path, right[c].path);
    EXPECT_EQ(left[c].units, right[c].units);
    EXPECT_EQ(left[c].components, right[c].components);
    EXPECT_EQ(left[c].description, right[c].description);
    if (left[c].doubles) {
      EXPECT_EQ(*left[c].doubles, *right[c].doubles) << left[c].path;
    } else {
      EXPECT_EQ(*left[c].ints, *right[c].ints) << left[c].path;
    }
  }
}

void expectSameRecording(const SimRecording& a, const SimRecording& b) {
  EXPECT_EQ(a.formatVersion, b.formatVersion);
  EXPECT_EQ(a.toolVersion, b.toolVersion);
  EXPECT_EQ(a.shotName, b.shotName);
  EXPECT_EQ(a.inputHash, b.inputHash);
  EXPECT_EQ(a.sampleRate, b.sampleRate);
  EXPECT_EQ(a.gravity, b.gravity);
  ASSERT_EQ(a.actors.size(), b.actors.size());
  for (size_t i = 0; i < a.actors.size(); ++i) {
    const ActorTrack &x = a.actors[i], &y = b.actors[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.model, y.model);
    EXPECT_EQ(x.behaviour, y.behaviour);
    EXPECT_EQ(x.mass, y.mass);
    EXPECT_EQ(x.stateNames, y.stateNames);
    ASSERT_EQ(x.events.size(), y.events.size());
    for (size_t e = 0; e < x.events.size(); ++e) {
      EXPECT_EQ(x.events[e].time, y.events[e].time);
      EXPECT_EQ(x.events[e].from, y.events[e].from);
      EXPECT_EQ(x.events[e].to, y.events[e].to);
    }
    ASSERT_EQ(x.joints.size(), y.joints.size());
    for (size_t j = 0; j < x.joints.size(); ++j) {
      EXPECT_EQ(x.joints[j].dof, y.joints[j].dof);
      EXPECT_EQ(x.joints[j].dofNames, y.joints[j].dofNames);
    }
    ASSERT_EQ(x.contacts.size(), y.contacts.size());
    for (size_t k = 0; k < x.contacts.size(); ++k) EXPECT_EQ(x.contacts[k].body, y.contacts[k].body);
    ASSERT_EQ(x.signals.size(), y.signals.size());
    for (size_t k = 0; k < x.signals.size(); ++k) {
      EXPECT_EQ(x.signals[k].name, y.signals[k].name);
      EXPECT_EQ(x.signals[k].units, y.signals[k].units);
      EXPECT_EQ(x.signals[k].description, y.signals[k].description);
    }
  }
  expectSameTracks(a, b);
}

TEST(SimCache, RoundTripKeepsEverythingInOrder) {
  const std::string path = tempDir() + "/nested/dir/sim.h5";
  const SimRecording original = recording(50);
  writeSimCache(path, original);
  const SimRecording back = readSimCache(path);
  expectSameRecording(original, back);
  EXPECT_EQ(back.actors[0].name, "anna");
  EXPECT_EQ(back.actors[1].name, "ben");
  EXPECT_EQ(back.actors[0].joints[0].name, "knee_l");  // creation order, not alphabetical
  EXPECT_EQ(back.actors[0].bodies[1].name, "thigh_l");
  ASSERT_EQ(back.actors[0].signals.size(), 3u);
  EXPECT_EQ(back.actors[0].signals[1].name, "active_leg");  // the controller's order
  EXPECT_EQ(back.actors[0].signals[0].description, "the speed aimed for");
  EXPECT_EQ(back.actors[0].signals[2].description, "");
  EXPECT_TRUE(back.actors[1].signals.empty());
  EXPECT_TRUE(verifySimCache(path));
  // No temporary file is left beside the target.
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(fs::path(path).parent_path())) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(SimCache, ZeroSamplesAndNoActorsWork) {
  const std::string dir = tempDir();
  SimRecording empty = recording(0);
  writeSimCache(dir + "/empty.h5", empty);
  expectSameRecording(empty, readSimCache(dir + "/empty.h5"));
  SimRecording noActors;
  noActors.shotName = "nobody";
  writeSimCache(dir + "/none.h5", noActors);
  EXPECT_TRUE(readSimCache(dir + "/none.h5").actors.empty());
  empty.actors[0].events.clear();
  writeSimCache(dir + "/noevents.h5", empty);
  EXPECT_TRUE(readSimCache(dir + "/noevents.h5").actors[0].events.empty());
}

TEST(SimCache, RewriteGivesIdenticalBytes) {
  const std::string dir = tempDir();
  writeSimCache(dir + "/a.h5", recording(300));
  sleep(1);  // a timestamp, if one were written, would now differ
  writeSimCache(dir + "/b.h5", recording(300));
  EXPECT_EQ(readBytes(dir + "/a.h5"), readBytes(dir + "/b.h5"));
}

TEST(SimCache, HeaderReadsOnlyRootAttributes) {
  const std::string dir = tempDir();
  writeSimCache(dir + "/sim.h5", recording(10));
  SimCacheHeader header;
  ASSERT_TRUE(readSimCacheHeader(dir + "/sim.h5", header));
  EXPECT_EQ(header.formatVersion, kSimCacheFormatVersion);
  EXPECT_EQ(header.shotName, "relay");
  EXPECT_EQ(header.inputHash, std::string(64, 'a'));
  EXPECT_FALSE(readSimCacheHeader(dir + "/missing.h5", header));
  writeBytes(dir + "/text.h5", "not hdf5\n");
  EXPECT_FALSE(readSimCacheHeader(dir + "/text.h5", header));
}

// Finds where the first chunk of `dataset` is stored in the file.
std::pair<haddr_t, hsize_t> firstChunk(const std::string& path, const std::string& dataset) {
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t data = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  const hsize_t origin[2] = {0, 0};
  unsigned filterMask = 0;
  haddr_t address = 0;
  hsize_t size = 0;
  H5Dget_chunk_info_by_coord(data, origin, &filterMask, &address, &size);
  H5Dclose(data);
  H5Fclose(file);
  return {address, size};
}

TEST(SimCache, FlippedByteFailsTheChecksum) {
  const std::string dir = tempDir();
  const std::string path = dir + "/sim.h5", broken = dir + "/broken.h5";
  writeSimCache(path, recording(200));
  const auto [address, size] = firstChunk(path, "actors/ben/joints/hip_l/torque");
  ASSERT_GT(size, 8u);
  std::string bytes = readBytes(path);
  ASSERT_LT(address + size, bytes.size());
  bytes[address + size / 2] ^= 0x10;
  writeBytes(broken, bytes);
  EXPECT_TRUE(verifySimCache(path));
  EXPECT_FALSE(verifySimCache(broken));
  try {
    readSimCache(broken);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, broken);
    EXPECT_NE(std::string(error.what()).find("actors/ben/joints/hip_l/torque"), std::string::npos)
        << error.what();
  }
}

TEST(SimCache, OtherFormatVersionIsAnInputError) {
  const std::string path = tempDir() + "/sim.h5";
  SimRecording old = recording(5);
  old.formatVersion = kSimCacheFormatVersion + 1;
  writeSimCache(path, old);
  try {
    readSimCache(path);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("was written by format version " + std::to_string(kSimCacheFormatVersion + 1)),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("re-run the sim stage"), std::string::npos) << message;
  }
}

TEST(SimCache, NonCacheFilesAreInputErrors) {
  const std::string dir = tempDir();
  writeBytes(dir + "/text.h5", "time,x\n0,1\n");
  EXPECT_THROW(readSimCache(dir + "/text.h5"), InputError);
  EXPECT_THROW(readSimCache(dir + "/missing.h5"), InputError);
  EXPECT_FALSE(verifySimCache(dir + "/text.h5"));
  // An HDF5 file without the sim cache's attributes.
  hid_t file = H5Fcreate((dir + "/other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(file);
  try {
    readSimCache(dir + "/other.h5");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("format_version"), std::string::npos) << error.what();
  }
}

TEST(SimCache, MismatchedChannelLengthIsARunError) {
  const std::string dir = tempDir();
  SimRecording bad = recording(5);
  bad.actors[1].joints[1].torque.pop_back();
  try {
    writeSimCache(dir + "/sim.h5", bad);
    FAIL() << "expected RunError";
  } catch (const RunError& error) {
    EXPECT_NE(std::string(error.what()).find("actors/ben/joints/hip_l/torque"), std::string::npos);
  }
  EXPECT_TRUE(fs::is_empty(dir));  // neither the target nor a temporary file
}

TEST(SimCache, H5dumpReadsTheLayout) {
  if (!fs::exists("/usr/bin/h5dump")) GTEST_SKIP() << "h5dump is not installed";
  const std::string path = tempDir() + "/sim.h5";
  writeSimCache(path, recording(20));
  const std::string command = "/usr/bin/h5dump -H -p '" + path + "' > '" + path + ".txt' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string header = readBytes(path + ".txt");
  EXPECT_NE(header.find("FLETCHER32"), std::string::npos);
  EXPECT_NE(header.find("DEFLATE"), std::string::npos);
  EXPECT_NE(header.find("\"state_names\""), std::string::npos);
}

}  // namespace
}  // namespace athletics
