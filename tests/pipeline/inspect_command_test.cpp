// Runs build/bin/athletics inspect on a cache written here; skipped until the binary exists.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "athletics/sim_cache.hpp"
#include "support/png_files.hpp"
#include "support/test_files.hpp"

namespace athletics {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = std::string(ATHLETICS_BINARY_DIR) + "/bin/athletics";

using test_files::CommandRun;
using test_files::countPixels;

class InspectCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kBinary)) GTEST_SKIP() << kBinary << " is not built yet";
    dir_ = test_files::freshTempDir("inspect_test");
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
    anna.signals = {{"desired_speed", "m/s", "the speed aimed for", {}}};
    JointTrack knee{"knee_l", 1, {"knee_l_flex"}, {}, {}, {}};
    JointTrack hip{"hip_l", 3, {"hip_l_roll", "hip_l_pitch", "hip_l_yaw"}, {}, {}, {}};
    for (int i = 0; i < 6; ++i) {
      rec.time.push_back(0.1 * i);
      for (double v : {1.0 * i, 2.0 * i, 0.9}) anna.com.push_back(v);
      anna.state.push_back(i < 3 ? 0 : 1);
      for (double v : {0.0, 0.0, 0.0, 1.0}) anna.bodies[0].orientation.push_back(v);
      for (double v : {0.0, 0.0, 1.0}) anna.bodies[0].position.push_back(v);
      knee.angle.push_back(0.5 * i);
      anna.signals[0].values.push_back(3.0 + 0.1 * i);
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
  EXPECT_NE(run.out.find("actors/anna/controller/desired_speed [6] m/s  # the speed aimed for\n"), std::string::npos) << run.out;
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

// A 1.5 s run of 'rita' (60 kg) at 100 Hz whose feet load and unload in single samples, so the
// 3 % body-weight crossings (17.65 N) are known by hand: left stances (0.10, 0.30), (0.60, 0.80),
// (1.10, 1.30), right (0.35, 0.55), (0.85, 1.05); each foot's 600 N shared by a heel sphere
// (foot_*) and a toe sphere (toes_*). A touchdown at sample time T is at
// T + 0.01 * 17.65 / 600 = T + 0.0003 s (counting one sphere only would give T + 0.0006 s), a
// liftoff after the last loaded sample T at T + 0.01 * (600 − 17.65) / 600 = T + 0.0097 s.
class InspectGait : public InspectCommand {
 protected:
  void SetUp() override {
    if (!fs::exists(kBinary)) GTEST_SKIP() << kBinary << " is not built yet";
    dir_ = test_files::freshTempDir("inspect_gait_synthetic");
    cache_ = dir_ + "/run.h5";
    writeSimCache(cache_, runRecording());
  }

  static bool inStance(double t, const std::vector<std::pair<double, double>>& stances) {
    for (const auto& [on, off] : stances)
      if (t > on + 1e-9 && t < off + 1e-9) return true;
    return false;
  }

  static SimRecording runRecording() {
    SimRecording rec;
    rec.toolVersion = "0.1.0";
    rec.shotName = "synthetic_run";
    rec.inputHash = "def456";
    rec.sampleRate = 100;
    ActorTrack rita;
    rita.name = "rita";
    rita.model = "woman";
    rita.behaviour = "run";
    rita.mass = 60;
    rita.stateNames = {"flight"};
    const std::vector<std::pair<double, double>> left{{0.10, 0.30}, {0.60, 0.80}, {1.10, 1.30}};
    const std::vector<std::pair<double, double>> right{{0.35, 0.55}, {0.85, 1.05}};
    rita.contacts = {{"foot_l/heel", "foot_l", {}, {}}, {"toes_l/tip", "toes_l", {}, {}},
                     {"foot_r/heel", "foot_r", {}, {}}, {"toes_r/tip", "toes_r", {}, {}},
                     {"hand_l/palm", "hand_l", {}, {}}};
    JointTrack hipL{"hip_l", 3, {"hip_l_roll", "hip_l_pitch", "hip_l_yaw"}, {}, {}, {}};
    JointTrack kneeL{"knee_l", 1, {"knee_l_pitch"}, {}, {}, {}};
    JointTrack hipR{"hip_r", 3, {"hip_r_roll", "hip_r_pitch", "hip_r_yaw"}, {}, {}, {}};
    JointTrack kneeR{"knee_r", 1, {"knee_r_pitch"}, {}, {}, {}};
    for (int i = 0; i <= 150; ++i) {
      const double t = 0.01 * i;
      rec.time.push_back(t);
      for (double v : {4 * t, 0.0, 1.0}) rita.com.push_back(v);
      for (double v : {4.0, 0.0, 0.0}) rita.comVelocity.push_back(v);
      rita.state.push_back(0);
      const double loads[5] = {inStance(t, left) ? 300.0 : 0, inStance(t, left) ? 300.0 : 0,
                               inStance(t, right) ? 300.0 : 0, inStance(t, right) ? 300.0 : 0,
                               500.0};  // the hand is not a foot: it must not count
      for (size_t c = 0; c < 5; ++c) {
        for (double v : {0.0, 0.0, loads[c]}) rita.contacts[c].force.push_back(v);
        for (double v : {4 * t, c < 2 ? 0.1 : -0.1, loads[c] > 0 ? 0.0 : 0.05}) rita.contacts[c].position.push_back(v);
      }
      // A hip-knee loop per stride (period 0.5 s): hip pitch −0.5 sin, knee 0.7 − 0.6 cos.
      const double phase = 2 * M_PI * t / 0.5;
      for (double v : {0.0, -0.5 * std::sin(phase), 0.0}) hipL.angle.push_back(v);
      kneeL.angle.push_back(0.7 - 0.6 * std::cos(phase));
      for (double v : {0.0, 0.5 * std::sin(phase), 0.0}) hipR.angle.push_back(v);
      kneeR.angle.push_back(0.7 + 0.6 * std::cos(phase));
    }
    for (std::vector<double>* channel : {&rita.comAcceleration, &rita.angularMomentum, &rita.contactForce,
                                         &rita.disturbanceForce})
      channel->assign(rita.com.size(), 0.0);
    for (JointTrack* joint : {&hipL, &kneeL, &hipR, &kneeR}) joint->desired = joint->torque = joint->angle;
    rita.joints = {hipL, kneeL, hipR, kneeR};
    rec.actors = {rita};
    return rec;
  }
};

TEST_F(InspectGait, StepsFromTheFootForcesOfBothSpheres) {
  const CommandRun run = inspect(cache_ + " --gait");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("> 17.7 N (3% of body weight)"), std::string::npos) << run.out;
  // L1 → R1 → L2 → R2 → L3: four steps of 0.25 s (4 steps/s), stance 0.3097 − 0.1003, flight
  // 0.3503 − 0.3097; the spheres move with the COM (4t), so 1 m a step at 4 m/s; the left
  // foot's spheres at y = 0.1, the right's at −0.1: 0.2 m wide.
  EXPECT_NE(run.out.find("4 steps, 0 with double support"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("   1  left      0.1003     0.3097     0.3503    0.209    0.041      4.00    1.000    2.000    0.200    4.00"),
            std::string::npos) << run.out;
  EXPECT_NE(run.out.find("   4  right     0.8503     1.0597     1.1003    0.209    0.041      4.00    1.000        -    0.200    4.00"),
            std::string::npos) << run.out;
  const CommandRun late = inspect(cache_ + " --gait --from 0.5 --to 1.2");
  ASSERT_EQ(late.exitCode, 0) << late.out;
  EXPECT_NE(late.out.find("summary over 0.500-1.200 s (* = outside the window): 2 steps"), std::string::npos) << late.out;
}

TEST_F(InspectGait, JsonIsValidAndHasTheStances) {
  const CommandRun run = inspect(cache_ + " --gait --json --actor rita");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("{\"foot\": \"right\", \"touchdown\": 0.350294"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"stride_length\": null"), std::string::npos) << run.out;  // the last step has no stride
  if (fs::exists("/usr/bin/python3")) {
    std::ofstream(dir_ + "/gait.json") << run.out;
    EXPECT_EQ(std::system(("/usr/bin/python3 -m json.tool '" + dir_ + "/gait.json' > /dev/null").c_str()), 0) << run.out;
  }
}

TEST_F(InspectGait, CompareNamesTheSourceOfEveryNumber) {
  const CommandRun run = inspect(cache_ + " --gait --compare --root " + std::string(ATHLETICS_SOURCE_DIR));
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("the row nearest our speed: 4 m/s"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("cavanagh_kram_1989: Cavanagh, P. R., Kram, R. (1989)"), std::string::npos) << run.out;
  const CommandRun missing = inspect(cache_ + " --gait --compare --root " + dir_);
  EXPECT_EQ(missing.exitCode, 2) << missing.out;
  EXPECT_NE(missing.out.find("human_running.yaml"), std::string::npos) << missing.out;
}

TEST_F(InspectGait, PhasePlotOfTheFirstStrideAfterFrom) {
  const std::string png = dir_ + "/plots/phase.png";
  const CommandRun run = inspect(cache_ + " --phase-plot -o " + png + " --from 0.2");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  // The first left touchdown after 0.2 s is the second one; the stride ends at the third.
  EXPECT_NE(run.out.find("left stride of rita, touchdown 0.6003 s, liftoff 0.8097 s, next touchdown 1.1003 s"),
            std::string::npos) << run.out;
  const RgbImage image = test_files::readPngRgb(png);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  EXPECT_GT(countPixels(image, {31, 119, 180}), 500u);  // the curve: a loop of ~60° by ~70°
  EXPECT_GT(countPixels(image, {214, 39, 40}), 40u);    // touchdown, on the plot and in the legend
  EXPECT_GT(countPixels(image, {44, 160, 44}), 60u);    // liftoff
  EXPECT_GT(countPixels(image, {255, 127, 14}), 40u);   // next touchdown
  // Written atomically: nothing but the PNG in its folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ + "/plots"), fs::directory_iterator()), 1);

  const CommandRun right = inspect(cache_ + " --phase-plot --side right -o " + dir_ + "/right.png");
  ASSERT_EQ(right.exitCode, 0) << right.out;
  EXPECT_NE(right.out.find("touchdown 0.3503 s, liftoff 0.5597 s, next touchdown 0.8503 s"), std::string::npos) << right.out;
}

TEST_F(InspectGait, BadGaitArgumentsExitWithTwo) {
  auto expectBad = [&](const std::string& arguments, const std::string& message) {
    const CommandRun run = inspect(arguments);
    EXPECT_EQ(run.exitCode, 2) << arguments << "\n" << run.out;
    EXPECT_NE(run.out.find(message), std::string::npos) << arguments << "\n" << run.out;
  };
  expectBad(cache_ + " --phase-plot", "needs -o FILE.png");
  expectBad(cache_ + " --phase-plot --side middle -o x.png", "'middle' is not left or right");
  expectBad(cache_ + " --phase-plot --from 0.7 -o " + dir_ + "/x.png", "no complete left stride");
  expectBad(cache_ + " --phase-plot --from 0.2 --to 1.0 -o " + dir_ + "/x.png", "its left touchdowns: 0.100, 0.600, 1.100 s");
  expectBad(cache_ + " --gait --actor nobody", "no actor 'nobody' in the cache; it has rita (run)");
  expectBad(cache_ + " --gait --from 1 --to 0.5", "is after --to");
  expectBad(cache_ + " --compare", "--compare: goes with --gait");
  expectBad(cache_ + " --side left", "goes with --phase-plot");
  expectBad(cache_ + " --json --csv actors/rita/com", "goes alone or with --gait");
  EXPECT_FALSE(fs::exists(dir_ + "/x.png"));
}

TEST_F(InspectCommand, GaitNeedsFootContacts) {
  // anna runs but her recording has no contact spheres: a clear error, not an empty report.
  const CommandRun run = inspect(cache_ + " --gait");
  EXPECT_EQ(run.exitCode, 2) << run.out;
  EXPECT_NE(run.out.find("no contact spheres on a left foot segment"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace athletics
