// Runs build/bin/athletics inspect on a cache written here; skipped until the binary exists.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "athletics/sim_cache.hpp"
#include "support/test_files.hpp"

namespace athletics {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = std::string(ATHLETICS_BINARY_DIR) + "/bin/athletics";

using test_files::CommandRun;

class InspectCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kBinary)) GTEST_SKIP() << kBinary << " is not built yet";
    dir_ = (fs::temp_directory_path() / ("inspect_test_" + std::to_string(getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cache_ = dir_ + "/sim.h5";
    writeSimCache(cache_, recording());
  }

  static SimRecording recording() {
    SimRecording rec;
    rec.toolVersion = "0.1.0";
    rec.shotName = "hurdles \"final\"";
    rec.inputHash = "abc123";
    rec.sampleRate = 10;
    ActorTrack anna;
    anna.name = "anna";
    anna.model = "adult_female";
    anna.behaviour = "run";
    anna.mass = 58;
    anna.stateNames = {"stand", "flight"};
    anna.events = {{0.3, "stand", "flight"}};
    anna.bodies = {{"pelvis", {}, {}}};
    JointTrack knee{"knee_l", 1, {"knee_l_flex"}, {}, {}, {}};
    JointTrack hip{"hip_l", 3, {"hip_l_roll", "hip_l_pitch", "hip_l_yaw"}, {}, {}, {}};
    for (int i = 0; i < 6; ++i) {
      rec.time.push_back(0.1 * i);
      for (double v : {1.0 * i, 2.0 * i, 0.9}) anna.com.push_back(v);
      anna.state.push_back(i < 3 ? 0 : 1);
      for (double v : {0.0, 0.0, 0.0, 1.0}) anna.bodies[0].orientation.push_back(v);
      for (double v : {0.0, 0.0, 1.0}) anna.bodies[0].position.push_back(v);
      knee.angle.push_back(0.5 * i);
      for (double v : {0.1, 0.2 * i, 0.3}) hip.angle.push_back(v);
    }
    for (std::vector<double>* channel : {&anna.comVelocity, &anna.comAcceleration, &anna.angularMomentum,
                                         &anna.contactForce, &anna.disturbanceForce})
      *channel = anna.com;
    knee.desired = knee.torque = knee.angle;
    hip.desired = hip.torque = hip.angle;
    anna.joints = {knee, hip};
    rec.actors = {anna};
    return rec;
  }

  CommandRun inspect(const std::string& arguments) const {
    return test_files::runCommand("'" + kBinary + "' inspect " + arguments);
  }

  std::string dir_, cache_;
};

std::string readText(const std::string& path) { return test_files::readBytes(path); }

TEST_F(InspectCommand, SummaryNamesActorsAndStates) {
  const CommandRun run = inspect(cache_);
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("abc123"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("adult_female"), std::string::npos);
  EXPECT_NE(run.out.find("6 samples at 10 Hz"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("flight"), std::string::npos);
}

TEST_F(InspectCommand, ChannelsListShapesAndUnits) {
  const CommandRun run = inspect(cache_ + " --channels");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("actors/anna/com [6,3] m\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("actors/anna/joints/knee_l/angle [6,1] rad\n"), std::string::npos);
  EXPECT_NE(run.out.find("actors/anna/bodies/pelvis/orientation [6,4] 1\n"), std::string::npos);
  EXPECT_NE(run.out.find("time [6] s\n"), std::string::npos);
}

TEST_F(InspectCommand, EventsAreListed) {
  const CommandRun run = inspect(cache_ + " --events");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("stand → flight"), std::string::npos) << run.out;
}

TEST_F(InspectCommand, CsvNamesColumnsByComponent) {
  const CommandRun run = inspect(cache_ + " --csv /actors/anna/com actors/anna/joints/hip_l/angle.hip_l_pitch "
                                   "actors/anna/joints/knee_l/angle --from 0.15 -o " + dir_ + "/out.csv");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  const std::string csv = readText(dir_ + "/out.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "time,actors/anna/com.x,actors/anna/com.y,actors/anna/com.z,"
            "actors/anna/joints/hip_l/angle.hip_l_pitch,actors/anna/joints/knee_l/angle.knee_l_flex");
  EXPECT_NE(csv.find("\n0.2,2,4,0.9,0.4,1\n"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header and samples 2..5
}

TEST_F(InspectCommand, UnknownChannelSuggestsTheNearest) {
  const CommandRun run = inspect(cache_ + " --csv actors/ana/com");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.out.find("unknown channel 'actors/ana/com'"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("did you mean 'actors/anna/com'"), std::string::npos) << run.out;
}

TEST_F(InspectCommand, JsonIsValidAndEscaped) {
  const CommandRun run = inspect(cache_ + " --json");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("\"shot\": \"hurdles \\\"final\\\"\""), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"states\": {\"stand\": 0.3"), std::string::npos) << run.out;
  if (fs::exists("/usr/bin/python3")) {
    std::ofstream(dir_ + "/summary.json") << run.out;
    const std::string check = "/usr/bin/python3 -m json.tool '" + dir_ + "/summary.json' > /dev/null";
    EXPECT_EQ(std::system(check.c_str()), 0) << run.out;
  }
}

TEST_F(InspectCommand, PlotWritesAPng) {
  const std::string png = dir_ + "/plots/hip_knee.png";
  const CommandRun run = inspect(cache_ + " --plot actors/anna/joints/knee_l/angle "
                                   "actors/anna/joints/hip_l/angle.hip_l_pitch -o " + png);
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_EQ(readText(png).substr(1, 3), "PNG");
}

TEST_F(InspectCommand, BadArgumentsExitWithTwo) {
  EXPECT_EQ(inspect(cache_ + " --plot time actors/anna/joints/knee_l/angle").exitCode, 2);  // no -o
  EXPECT_EQ(inspect(cache_ + " --plot time actors/anna/com -o x.png").exitCode, 2);  // 3 columns
  EXPECT_EQ(inspect(cache_ + " --frobnicate").exitCode, 2);
  EXPECT_EQ(inspect("").exitCode, 2);
  EXPECT_EQ(inspect(dir_ + "/missing.h5").exitCode, 2);
  const CommandRun help = inspect("--help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("usage: athletics inspect"), std::string::npos);
}

}  // namespace
}  // namespace athletics
