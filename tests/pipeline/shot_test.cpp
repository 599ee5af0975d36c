#include "athletics/shot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "athletics/errors.hpp"

namespace athletics {
namespace {

namespace fs = std::filesystem;

// A minimal valid shot; tests replace one line to make one mistake.
const char* kMinimal =
    "shot: test\n"                           // 1
    "frames: [1, 48]\n"                      // 2
    "fps: 24\n"                              // 3
    "actors:\n"                              // 4
    "  - name: ann\n"                        // 5
    "    model: woman\n"                     // 6
    "    behaviour: stand\n"                 // 7
    "    choreography:\n"                    // 8
    "      - {time: 0, pose: neutral}\n"     // 9
    "      - {time: 1, pose: bow}\n";        // 10

// A throw-away project root: a fake woman model, the real stand poses, one prop asset.
class ShotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / (std::string("athletics_shot_test_") + info->test_suite_name() + "_" +
                                         info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    write("assets/models/woman/model.yaml", "segments:\n  - name: pelvis\n  - name: torso\n  - name: head\n");
    write("assets/models/man/model.yaml", "segments:\n  - name: pelvis\n  - name: torso\n");
    fs::create_directories(root_ / "assets/behaviours");
    fs::copy_file(fs::path(ATHLETICS_SOURCE_DIR) / "assets/behaviours/stand.yaml",
                  root_ / "assets/behaviours/stand.yaml");
    write("assets/props/box.obj", "v 0 0 0\n");
    write("secret.txt", "not an asset\n");
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string write(const std::string& relative, const std::string& bytes) {
    const fs::path path = root_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
  }
  Shot load(const std::string& yaml) { return loadShot(write("shot.yaml", yaml), root_.string()); }

  // Loads `yaml`, expects an InputError at LINE:COL for `keyPath` whose message contains `text`.
  void expectError(const std::string& yaml, int line, int column, const std::string& keyPath,
                   const std::string& text) {
    try {
      load(yaml);
      ADD_FAILURE() << "no error; expected " << keyPath << ": " << text;
    } catch (const InputError& error) {
      EXPECT_EQ(error.where().file, (root_ / "shot.yaml").string());
      EXPECT_EQ(error.where().line, line) << error.what();
      EXPECT_EQ(error.where().column, column) << error.what();
      EXPECT_EQ(error.keyPath(), keyPath) << error.what();
      EXPECT_NE(std::string(error.what()).find(text), std::string::npos)
          << "message: " << error.what() << "\nexpected to contain: " << text;
    }
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  }

  fs::path root_;
};

TEST_F(ShotTest, MinimalShotGetsDefaults) {
  const Shot shot = load(kMinimal);
  EXPECT_EQ(shot.name, "test");
  EXPECT_EQ(shot.firstFrame, 1);
  EXPECT_EQ(shot.lastFrame, 48);
  EXPECT_DOUBLE_EQ(shot.duration(), 2.0);
  ASSERT_EQ(shot.actors.size(), 1u);
  const Actor& ann = shot.actors[0];
  EXPECT_EQ(ann.model, "woman");
  EXPECT_FALSE(ann.allowFall);
  ASSERT_EQ(ann.choreography.size(), 2u);
  EXPECT_EQ(ann.choreography[1].names.at("pose"), "bow");
  EXPECT_DOUBLE_EQ(ann.choreography[1].ramp, 0.5);
  EXPECT_DOUBLE_EQ(shot.sim.sampleRate, 240);
  EXPECT_EQ(shot.camera.type, "look_at");
  EXPECT_DOUBLE_EQ(shot.environment.groundStiffness, Environment().groundStiffness);
}

TEST_F(ShotTest, EveryFieldIsReadAndDegreesBecomeRadians) {
  const Shot shot = load(std::string(kMinimal) +
                         "    start: {position: [1, 2], heading: 90}\n"
                         "    allow_fall: true\n"
                         "environment:\n"
                         "  ground: {stiffness: 2e6, dissipation: 2, static_friction: 1.0, dynamic_friction: 0.7,"
                         " viscous_friction: 0.1}\n"
                         "  props:\n"
                         "    - {name: box, asset: assets/props/box.obj, position: [3, 0, 0], heading: 45, scale: 2}\n"
                         "disturbances:\n"
                         "  - {actor: ann, body: torso, start: 0.5, duration: 0.2, force: [60, 0, 0]}\n"
                         "sim: {sample_rate: 480, accuracy: 1e-4, newton_convergence: 0.1}\n"
                         "camera: {type: tracking, actor: ann, offset: [1, 2, 3], smoothing: 1, fov: 50,"
                         " aperture: 0.01, focus_distance: 4}\n"
                         "lights:\n"
                         "  - {type: sun, direction: [0, 0, -1], color: [1, 0.9, 0.8], intensity: 3, angle: 1}\n"
                         "  - {type: point, position: [0, 0, 3], intensity: 100}\n"
                         "render: {resolution: [640, 360], samples: 4, max_bounces: 2, shutter: 0.25}\n");
  const Actor& ann = shot.actors[0];
  EXPECT_DOUBLE_EQ(ann.startHeadingRad, M_PI / 2);
  EXPECT_DOUBLE_EQ(ann.startPosition[1], 2);
  EXPECT_TRUE(ann.allowFall);
  EXPECT_DOUBLE_EQ(shot.environment.dynamicFriction, 0.7);
  ASSERT_EQ(shot.environment.props.size(), 1u);
  EXPECT_EQ(shot.environment.props[0].asset, "assets/props/box.obj");
  EXPECT_DOUBLE_EQ(shot.environment.props[0].headingRad, M_PI / 4);
  EXPECT_DOUBLE_EQ(shot.environment.props[0].scale[2], 2);
  ASSERT_EQ(shot.disturbances.size(), 1u);
  EXPECT_EQ(shot.disturbances[0].body, "torso");
  EXPECT_DOUBLE_EQ(shot.disturbances[0].force[0], 60);
  EXPECT_DOUBLE_EQ(shot.sim.accuracy, 1e-4);
  EXPECT_DOUBLE_EQ(shot.sim.newtonConvergence, 0.1);
  EXPECT_EQ(shot.camera.actor, "ann");
  EXPECT_DOUBLE_EQ(shot.camera.fovDeg, 50);
  ASSERT_EQ(shot.lights.size(), 2u);
  EXPECT_EQ(shot.lights[1].type, "point");
  EXPECT_EQ(shot.render.width, 640);
  EXPECT_DOUBLE_EQ(shot.render.shutter, 0.25);
}

// ---- one test per kind of mistake ----

TEST_F(ShotTest, MalformedYaml) {
  expectError("shot: test\nframes: [1, 48\nfps: 24\n", 3, 4, "", "YAML syntax error");
}

TEST_F(ShotTest, StringWhereNumberExpected) {
  expectError(replaced(kMinimal, "fps: 24", "fps: fast"), 3, 6, "fps", "expected a number in fps, got 'fast'");
}

TEST_F(ShotTest, QuotedNumberIsAString) {
  expectError(replaced(kMinimal, "fps: 24", "fps: \"24\""), 3, 6, "fps", "expected a number");
}

TEST_F(ShotTest, ScalarWhereListExpected) {
  expectError(replaced(kMinimal, "frames: [1, 48]", "frames: 48"), 2, 9, "frames", "expected a list, got '48'");
}

TEST_F(ShotTest, FractionWhereWholeNumberExpected) {
  expectError(replaced(kMinimal, "[1, 48]", "[1, 48.5]"), 2, 13, "frames[1]", "expected a whole number");
}

TEST_F(ShotTest, UnknownKeyWithSuggestion) {
  expectError(replaced(kMinimal, "    behaviour: stand", "    behavior: stand"), 7, 5, "actors[0].behavior",
              "unknown key 'behavior'; did you mean 'behaviour'?");
}

TEST_F(ShotTest, UnknownTopLevelKeyTransposed) {
  expectError(replaced(kMinimal, "frames:", "frmaes:"), 2, 1, "frmaes", "did you mean 'frames'?");
}

TEST_F(ShotTest, UnknownKeyFarFromAnyListsAllowed) {
  expectError(std::string(kMinimal) + "colour_grading: warm\n", 11, 1, "colour_grading", "allowed here: 'shot'");
}

TEST_F(ShotTest, KeyNotForThisCameraType) {
  expectError(std::string(kMinimal) + "camera: {type: look_at, path: [[0, 0, 1], [1, 0, 1]]}\n", 11, 25, "camera.path",
              "unknown key 'path' for a look_at camera");
}

TEST_F(ShotTest, TrackingCameraNeedsAnActor) {
  expectError(std::string(kMinimal) + "camera: {type: tracking}\n", 11, 9, "camera", "missing required key 'actor'");
  expectError(std::string(kMinimal) + "camera: {type: tracking, actor: bob}\n", 11, 33, "camera.actor",
              "unknown actor 'bob'");
}

TEST_F(ShotTest, DollyPathNeedsTwoPoints) {
  expectError(std::string(kMinimal) + "camera: {type: dolly, path: [[0, 0, 1]]}\n", 11, 29, "camera.path",
              "at least 2 points");
}

TEST_F(ShotTest, UnknownCameraTypeSuggests) {
  expectError(std::string(kMinimal) + "camera: {type: lookat}\n", 11, 16, "camera.type",
              "unknown camera type 'lookat'; did you mean 'look_at'?");
}

TEST_F(ShotTest, LightKeyOfAnotherType) {
  expectError(std::string(kMinimal) + "lights:\n  - {type: point, angle: 2}\n", 12, 19, "lights[0].angle",
              "unknown key 'angle' for a point light");
}

TEST_F(ShotTest, ZeroLightDirection) {
  expectError(std::string(kMinimal) + "lights:\n  - {type: sun, direction: [0, 0, 0]}\n", 12, 28,
              "lights[0].direction", "cannot be [0, 0, 0]");
}

TEST_F(ShotTest, MissingRequiredTopLevelKey) {
  expectError(replaced(kMinimal, "fps: 24\n", ""), 1, 1, "", "missing required key 'fps'");
}

TEST_F(ShotTest, MissingRequiredActorKeyPointsAtTheActor) {
  expectError(replaced(kMinimal, "    model: woman\n", ""), 5, 5, "actors[0]", "missing required key 'model'");
}

TEST_F(ShotTest, OutOfRangeStatesRangeAndUnit) {
  expectError(replaced(kMinimal, "fps: 24", "fps: 300"), 3, 6, "fps", "300 fps is out of range; allowed: 1–240 fps");
}

TEST_F(ShotTest, NewtonConvergenceOutOfRange) {
  expectError(std::string(kMinimal) + "sim: {newton_convergence: 2}\n", 11, 27, "sim.newton_convergence",
              "2 is out of range; allowed: 0.001–1");
}

TEST_F(ShotTest, OutOfRangeNested) {
  expectError(std::string(kMinimal) + "environment:\n  ground:\n    stiffness: 10\n", 13, 16,
              "environment.ground.stiffness", "10 Pa is out of range; allowed: 10000–1e9 Pa");
}

TEST_F(ShotTest, DynamicFrictionAboveStatic) {
  expectError(std::string(kMinimal) + "environment:\n  ground: {static_friction: 0.5, dynamic_friction: 0.6}\n", 12,
              52, "environment.ground.dynamic_friction", "must not exceed static_friction");
}

TEST_F(ShotTest, LastFrameBeforeFirst) {
  expectError(replaced(kMinimal, "[1, 48]", "[10, 5]"), 2, 14, "frames[1]", "allowed: 10–1e6");
}

TEST_F(ShotTest, ChoreographyTimeNotIncreasing) {
  expectError(replaced(kMinimal, "{time: 1, pose: bow}", "{time: 0, pose: bow}"), 10, 16,
              "actors[0].choreography[1].time", "strictly increasing");
}

TEST_F(ShotTest, ChoreographyTimeAfterTheShot) {
  expectError(replaced(kMinimal, "{time: 1, pose: bow}", "{time: 2, pose: bow}"), 10, 16,
              "actors[0].choreography[1].time", "allowed: 0 ≤ time < 2 s");
}

TEST_F(ShotTest, UnknownModelListsAllowed) {
  expectError(replaced(kMinimal, "model: woman", "model: wman"), 6, 12, "actors[0].model",
              "unknown model 'wman'; did you mean 'woman'? allowed: 'man', 'woman'");
}

TEST_F(ShotTest, UnknownBehaviourListsAllowed) {
  expectError(replaced(kMinimal, "behaviour: stand", "behaviour: dance"), 7, 16, "actors[0].behaviour",
              "unknown behaviour 'dance'; allowed: 'stand'");
}

TEST_F(ShotTest, UnknownPoseListsAllowed) {
  expectError(replaced(kMinimal, "pose: bow", "pose: curtsy"), 10, 25, "actors[0].choreography[1].pose",
              "unknown stand pose 'curtsy'; allowed: 'neutral', 'arms_raised', 'bend_forward', 'bow', 'arms_back'");
}

TEST_F(ShotTest, ParameterOfAnotherBehaviour) {
  expectError(replaced(kMinimal, "pose: bow", "speed: 3"), 10, 19, "actors[0].choreography[1].speed",
              "unknown key 'speed'");
}

TEST_F(ShotTest, UnknownDisturbanceBody) {
  expectError(std::string(kMinimal) +
                  "disturbances:\n  - {actor: ann, body: torsoo, start: 0.5, duration: 0.2, force: [60, 0, 0]}\n",
              12, 24, "disturbances[0].body", "did you mean 'torso'? allowed: 'pelvis', 'torso', 'head'");
}

TEST_F(ShotTest, DisturbanceForNoActor) {
  expectError(std::string(kMinimal) +
                  "disturbances:\n  - {actor: bob, body: torso, start: 0.5, duration: 0.2, force: [60, 0, 0]}\n",
              12, 13, "disturbances[0].actor", "unknown actor 'bob'; allowed: 'ann'");
}

TEST_F(ShotTest, DisturbanceTooStrong) {
  expectError(std::string(kMinimal) +
                  "disturbances:\n  - {actor: ann, body: torso, start: 0.5, duration: 0.2, force: [0, 3000, 0]}\n",
              12, 65, "disturbances[0].force", "|force| = 3000 N is out of range; allowed: ≤ 2000 N");
}

TEST_F(ShotTest, AssetPathEscapingAssets) {
  expectError(std::string(kMinimal) + "environment:\n  props:\n    - {name: x, asset: ../../etc/passwd}\n", 13, 24,
              "environment.props[0].asset", "is outside assets/");
}

TEST_F(ShotTest, AssetPathInsideRootButOutsideAssets) {
  expectError(std::string(kMinimal) + "environment:\n  props:\n    - {name: x, asset: assets/../secret.txt}\n", 13,
              24, "environment.props[0].asset", "is outside assets/");
}

TEST_F(ShotTest, NonexistentAsset) {
  expectError(std::string(kMinimal) + "environment:\n  props:\n    - {name: x, asset: assets/props/horse.obj}\n", 13,
              24, "environment.props[0].asset", "'assets/props/horse.obj' does not exist");
}

TEST_F(ShotTest, DuplicateActorNames) {
  expectError(std::string(kMinimal) + "  - {name: ann, model: man, behaviour: stand}\n", 11, 12, "actors[1].name",
              "duplicate actor name 'ann' (also actors[0])");
}

TEST_F(ShotTest, DuplicateYamlKeys) {
  expectError(replaced(kMinimal, "fps: 24\n", "fps: 24\nfps: 25\n"), 4, 1, "fps",
              "duplicate key 'fps' (first given on line 3)");
}

TEST_F(ShotTest, EmptyFile) {
  try {
    load("");
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().line, 0);
    EXPECT_NE(std::string(error.what()).find("the file is empty"), std::string::npos) << error.what();
  }
  EXPECT_THROW(load("# only a comment\n\n"), InputError);
}

TEST_F(ShotTest, BinaryFileWithNul) {
  expectError(std::string("shot: test\nfr\0mes: 1\n", 21), 2, 3, "", "NUL byte");
}

TEST_F(ShotTest, InvalidUtf8) {
  expectError("shot: t\xC3\xA9st\nfps: \xFF\n", 2, 6, "", "invalid UTF-8 (byte 0xFF)");
}

TEST_F(ShotTest, FileThatDoesNotExist) {
  const std::string missing = (root_ / "shots/nope.yaml").string();
  try {
    loadShot(missing, root_.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, missing);
    EXPECT_EQ(error.where().line, 0);
    EXPECT_NE(std::string(error.what()).find("no such file"), std::string::npos) << error.what();
  }
}

TEST_F(ShotTest, NonFiniteNumbers) {
  expectError(replaced(kMinimal, "fps: 24", "fps: .nan"), 3, 6, "fps", "'.nan' is not a finite number");
  expectError(replaced(kMinimal, "{time: 1,", "{time: .inf,"), 10, 16, "actors[0].choreography[1].time",
              "not a finite number");
}

TEST_F(ShotTest, NoActors) {
  expectError("shot: test\nframes: [1, 48]\nfps: 24\nactors: []\n", 4, 9, "actors", "at least one actor");
}

TEST_F(ShotTest, BadShotName) {
  expectError(replaced(kMinimal, "shot: test", "shot: My Shot"), 1, 7, "shot", "not a valid name");
}

// ---- the sim hash input ----

TEST_F(ShotTest, CanonicalIgnoresCameraLightsRenderCommentsAndKeyOrder) {
  const std::string base = simInputsCanonical(load(kMinimal));
  EXPECT_EQ(base, simInputsCanonical(load(std::string(kMinimal) +
                                          "camera: {type: dolly, path: [[0, 0, 1], [1, 0, 1]]}\n"
                                          "lights: [{type: sky, intensity: 2}]\n"
                                          "render: {samples: 64}\n")));
  // Comments, order of top-level and nested keys, flow vs block style.
  EXPECT_EQ(base, simInputsCanonical(load("# a comment\n"
                                          "fps: 24   # per second\n"
                                          "actors:\n"
                                          "  - behaviour: stand\n"
                                          "    model: woman\n"
                                          "    name: ann\n"
                                          "    choreography:\n"
                                          "      - pose: neutral\n"
                                          "        time: 0\n"
                                          "      - {pose: bow, time: 1.0}\n"
                                          "frames: [1, 48]\n"
                                          "shot: test\n")));
}

TEST_F(ShotTest, CanonicalChangesWithChoreography) {
  const std::string base = simInputsCanonical(load(kMinimal));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kMinimal, "pose: bow", "pose: arms_raised"))));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kMinimal, "{time: 1,", "{time: 1.0000000001,"))));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kMinimal, "{time: 1,", "{time: 1, ramp: 0.25,"))));
  EXPECT_NE(base, simInputsCanonical(load(std::string(kMinimal) + "sim: {sample_rate: 480}\n")));
  EXPECT_NE(base, simInputsCanonical(load(std::string(kMinimal) + "sim: {newton_convergence: 0.1}\n")));
  EXPECT_EQ(base, simInputsCanonical(load(std::string(kMinimal) + "sim: {newton_convergence: 0.01}\n")));  // the default
}

// ---- the shots in the repository ----

bool modelsExist() {
  std::error_code error;
  for (fs::directory_iterator it(fs::path(ATHLETICS_SOURCE_DIR) / "assets/models", error), end;
       !error && it != end; ++it) {
    if (fs::exists(it->path() / "model.yaml")) return true;
  }
  return false;
}

TEST(RepositoryShots, EveryShotLoads) {
  if (!modelsExist()) GTEST_SKIP() << "assets/models/*/model.yaml not generated yet";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(ATHLETICS_SOURCE_DIR) / "shots")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_NO_THROW({
      try {
        loadShot(entry.path().string(), ATHLETICS_SOURCE_DIR);
      } catch (const InputError& error) {
        ADD_FAILURE() << error.what();
        throw;
      }
    }) << entry.path();
  }
  EXPECT_GE(count, 1);
}

// ---- athletics check ----

struct CommandResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr, in separate files so they can be told apart
  std::string errors;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

CommandResult runAthletics(const std::string& arguments, const std::string& environment = "") {
  const fs::path binary = fs::path(ATHLETICS_BINARY_DIR) / "bin/athletics";
  const fs::path out = fs::temp_directory_path() / ("athletics_check_out_" + std::to_string(::getpid()));
  const fs::path err = fs::temp_directory_path() / ("athletics_check_err_" + std::to_string(::getpid()));
  const std::string command = environment + "'" + binary.string() + "' " + arguments + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.output = slurp(out);
  result.errors = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return result;
}

bool athleticsBuilt() { return fs::exists(fs::path(ATHLETICS_BINARY_DIR) / "bin/athletics"); }

TEST_F(ShotTest, CheckCommandRejectsBadShotWithExitCode2) {
  if (!athleticsBuilt()) GTEST_SKIP() << "bin/athletics not built yet";
  const std::string shot = write("shot.yaml", replaced(kMinimal, "fps: 24", "fps: 300"));
  const CommandResult result = runAthletics("check '" + shot + "' --root '" + root_.string() + "'");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.errors.find(shot + ":3:6: fps: 300 fps is out of range"), std::string::npos) << result.errors;
  EXPECT_EQ(result.output, "");
}

TEST_F(ShotTest, CheckCommandAcceptsGoodShot) {
  if (!athleticsBuilt()) GTEST_SKIP() << "bin/athletics not built yet";
  const std::string shot = write("shot.yaml", kMinimal);
  const CommandResult result = runAthletics("check '" + shot + "' --root '" + root_.string() + "'");
  EXPECT_EQ(result.exitCode, 0) << result.errors;
  EXPECT_EQ(result.output, shot + ": ok: shot 'test', 1 actor, frames 1-48 at 24 fps (2.0 s)\n");
}

TEST_F(ShotTest, CheckCommandTakesRootFromEnvironment) {
  if (!athleticsBuilt()) GTEST_SKIP() << "bin/athletics not built yet";
  const std::string shot = write("shot.yaml", kMinimal);
  const CommandResult result = runAthletics("check '" + shot + "'", "ATHLETICS_ROOT='" + root_.string() + "' ");
  EXPECT_EQ(result.exitCode, 0) << result.errors;
}

TEST(CheckCommand, RepositoryStandShot) {
  if (!athleticsBuilt()) GTEST_SKIP() << "bin/athletics not built yet";
  if (!modelsExist()) GTEST_SKIP() << "assets/models/*/model.yaml not generated yet";
  const CommandResult result =
      runAthletics(std::string("check '") + ATHLETICS_SOURCE_DIR + "/shots/stand.yaml'");
  EXPECT_EQ(result.exitCode, 0) << result.errors;
  EXPECT_NE(result.output.find("ok: shot 'stand', 1 actor, frames 1-240 at 24 fps (10.0 s)"), std::string::npos)
      << result.output;
}

TEST(CheckCommand, HelpAndBadArguments) {
  if (!athleticsBuilt()) GTEST_SKIP() << "bin/athletics not built yet";
  const CommandResult help = runAthletics("check --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.output.find("usage: athletics check"), std::string::npos) << help.output;
  EXPECT_EQ(runAthletics("check").exitCode, 2);
  EXPECT_EQ(runAthletics("check a.yaml --bogus").exitCode, 2);
}

}  // namespace
}  // namespace athletics

// The run behaviour's row of the behaviour table (issue 4): speed 2.5–5 m/s, heading in
// degrees, and the actor's start.speed.
namespace athletics {
namespace {

std::string runShot(const std::string& key0, const std::string& key1) {
  std::string text = kMinimal;
  const auto swap = [&](const std::string& from, const std::string& to) { text.replace(text.find(from), from.size(), to); };
  swap("behaviour: stand", "behaviour: run  ");
  swap("{time: 0, pose: neutral}", key0);
  swap("{time: 1, pose: bow}", key1);
  return text;
}

TEST_F(ShotTest, RunSpeedHeadingAndStartSpeedAreRead) {
  std::string text = runShot("{time: 0, speed: 4, heading: 90}", "{time: 1, speed: 3, ramp: 1}");
  text.replace(text.find("    choreography:"), 17, "    start: {speed: 3.5}\n    choreography:");
  const Shot shot = load(text);
  const Actor& actor = shot.actors.at(0);
  EXPECT_EQ(actor.behaviour, "run");
  EXPECT_DOUBLE_EQ(actor.startSpeed, 3.5);
  EXPECT_DOUBLE_EQ(actor.choreography.at(0).numbers.at("speed"), 4);
  EXPECT_NEAR(actor.choreography.at(0).numbers.at("heading"), M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(actor.choreography.at(1).numbers.at("speed"), 3);
  EXPECT_NE(simInputsCanonical(shot).find("speed 3.5"), std::string::npos);
}

TEST_F(ShotTest, RunSpeedChangesBeyondWhatTheRunnerFollowsAreRejected) {
  // kRunMaxSpeedChange (1 m/s per key), kRunMaxChangingSpeed (4.5 m/s) and kRunFastChangeOtherEnd
  // (4 m/s: the other end of a change to or from faster than 4.5), measured (shot.hpp).
  const auto run = [&](const std::string& start, const std::string& key0, const std::string& key1) {
    std::string text = runShot(key0, key1);
    if (!start.empty()) text.replace(text.find("    choreography:"), 17, "    start: {speed: " + start + "}\n    choreography:");
    return text;
  };
  EXPECT_NO_THROW(load(run("3", "{time: 0, speed: 3}", "{time: 1, speed: 4, ramp: 2}")));
  EXPECT_NO_THROW(load(run("4.5", "{time: 0, speed: 4.5}", "{time: 1, speed: 3.5, ramp: 2}")));
  EXPECT_NO_THROW(load(run("5", "{time: 0, speed: 5}", "{time: 1, speed: 5, heading: 20}")));  // steady 5 m/s
  EXPECT_NO_THROW(load(run("0", "{time: 0, speed: 4}", "{time: 1, speed: 3, ramp: 2}")));     // from a stand to 4
  EXPECT_NO_THROW(load(run("5", "{time: 0, speed: 5}", "{time: 1, speed: 4, ramp: 2}")));     // a slow-down from 5
  EXPECT_NO_THROW(load(run("4.75", "{time: 0, speed: 4.75}", "{time: 1, speed: 3.75, ramp: 2}")));
  EXPECT_NO_THROW(load(run("4", "{time: 0, speed: 4}", "{time: 1, speed: 5, ramp: 2}")));        // a speed-up from 4
  EXPECT_NO_THROW(load(run("3.75", "{time: 0, speed: 3.75}", "{time: 1, speed: 4.75, ramp: 2}")));
  expectError(run("4.5", "{time: 0, speed: 4.5}", "{time: 1, speed: 5, ramp: 2}"), 11, 9, "actors[0].choreography[1]",
              "a change of speed from 4.5 to 5 m/s is more than the runner follows; supported: changes of speed within "
              "2.5–4.5 m/s, and between 4 m/s or less and up to 5 m/s (faster than 4.5 m/s otherwise only as a "
              "steady run: start.speed and every speed key the same)");
  expectError(run("3", "{time: 0, speed: 3}", "{time: 1, speed: 5, ramp: 2}"), 11, 9, "actors[0].choreography[1]",
              "a change of speed from 3 to 5 m/s in one key is more than the runner follows; supported: at most 1 m/s "
              "per key (here 2.5–4 m/s;");
  expectError(run("5", "{time: 0, speed: 5}", "{time: 1, speed: 4.5}"), 11, 9, "actors[0].choreography[1]",
              "a change of speed from 5 to 4.5 m/s is more than the runner follows");
  expectError(run("4.25", "{time: 0, speed: 4.25}", "{time: 1, speed: 4.75}"), 11, 9, "actors[0].choreography[1]",
              "a change of speed from 4.25 to 4.75 m/s is more than the runner follows");  // from above 4 to above 4.5
  expectError(run("5", "{time: 0, speed: 5}", "{time: 1, speed: 3.5}"), 11, 9, "actors[0].choreography[1]",
              "a change of speed from 5 to 3.5 m/s in one key is more than the runner follows; supported: at most 1 m/s "
              "per key (here 4 m/s; a larger change as several keys, each reached before the next)");
  expectError(run("3", "{time: 0, speed: 3}", "{time: 1, speed: 4.5}"), 11, 9, "actors[0].choreography[1]",
              "a change of speed from 3 to 4.5 m/s in one key is more than the runner follows; supported: at most 1 m/s "
              "per key (here 2.5–4 m/s; a larger change as several keys, each reached before the next)");
  expectError(run("0", "{time: 0, speed: 5}", "{time: 1, speed: 4.5}"), 10, 9, "actors[0].choreography[0]",
              "from a stand to 5 m/s is more than the runner follows");
}

TEST_F(ShotTest, RunSpeedOutsideTheRunnersRangeIsRejected) {
  expectError(runShot("{time: 0, speed: 8}", "{time: 1, speed: 3}"), 9, 26, "actors[0].choreography[0].speed",
              "2.5–5 m/s");
}

TEST_F(ShotTest, RunTakesNoPose) {
  expectError(runShot("{time: 0, pose: bow}", "{time: 1, speed: 3}"), 9, 19, "actors[0].choreography[0].pose", "speed");
}

}  // namespace
}  // namespace athletics

// Run paths, stop cues and the runner's limits (issue 4, "what an animator can ask for").
namespace athletics {
namespace {

// A runner on a 90° corner of radius 32 m at 4 m/s, stopping on a cue: 4²/32 = 0.5 m/s², the most
// sideways acceleration check allows (kRunMaxLateralAcceleration). The turn, radius 6 m
// at 4 m/s, is beyond what the run controller holds and so rejected.
const char* kRunPath =
    "shot: test\n"                                          // 1
    "frames: [1, 240]\n"                                    // 2
    "fps: 24\n"                                             // 3
    "actors:\n"                                             // 4
    "  - name: bob\n"                                       // 5
    "    model: man\n"                                      // 6
    "    behaviour: run\n"                                  // 7
    "    start: {speed: 4}\n"                               // 8
    "    path:\n"                                           // 9
    "      corner_radius: 32\n"                             // 10
    "      points: [[0, 0], [40, 0], [40, 40]]\n"           // 11
    "    choreography:\n"                                   // 12
    "      - {time: 0, speed: 4}\n"                         // 13
    "      - {time: 8, stop: true}\n";                      // 14

const char* kPathPoints = "[[0, 0], [40, 0], [40, 40]]";

TEST_F(ShotTest, RunPathAndStopAreRead) {
  const Shot shot = load(kRunPath);
  const Actor& bob = shot.actors.at(0);
  ASSERT_TRUE(bob.path);
  ASSERT_EQ(bob.path->waypoints.size(), 3u);
  EXPECT_DOUBLE_EQ(bob.path->waypoints[1].x, 40);
  EXPECT_DOUBLE_EQ(bob.path->waypoints[1].cornerRadius, 32);
  EXPECT_DOUBLE_EQ(bob.path->waypoints[0].cornerRadius, 0);  // the ends are not corners
  EXPECT_DOUBLE_EQ(bob.path->waypoints[2].cornerRadius, 0);
  EXPECT_DOUBLE_EQ(bob.path->cornerRadius, 32);
  EXPECT_TRUE(bob.path->stopAtEnd);
  EXPECT_EQ(bob.choreography.at(1).numbers.at("stop"), 1);
  EXPECT_EQ(bob.choreography.at(1).numbers.size(), 1u);
}

TEST_F(ShotTest, RunPathSetsTheStartAndItsOwnRadii) {
  const Shot shot = load(replaced(replaced(kRunPath, "    start: {speed: 4}\n", ""), kPathPoints,
                                  "[[0, 0], [0, 40, 36], [40, 40]]"));  // 36 m of each 40 m segment
  const Actor& bob = shot.actors.at(0);
  EXPECT_DOUBLE_EQ(bob.path->waypoints[1].cornerRadius, 36);  // its own radius over corner_radius
  EXPECT_DOUBLE_EQ(bob.startSpeed, 0);                       // from a stand
  EXPECT_NEAR(bob.startHeadingRad, M_PI / 2, 1e-12);         // along the first segment, +Y
  EXPECT_DOUBLE_EQ(bob.startPosition[0], 0);
  // Given, the start may be up to 0.5 m off the first point and the heading agree within 5°.
  const Shot near = load(replaced(kRunPath, "start: {speed: 4}", "start: {speed: 4, position: [0.3, -0.4], heading: 3}"));
  EXPECT_DOUBLE_EQ(near.actors[0].startPosition[1], -0.4);
  EXPECT_DOUBLE_EQ(near.actors[0].startHeadingRad, 0);  // the path's, not the restatement's
}

TEST_F(ShotTest, RunPathWithoutStopAtEnd) {
  const Shot shot = load(replaced(kRunPath, "      corner_radius: 32\n", "      corner_radius: 32\n      stop_at_end: false\n"));
  EXPECT_FALSE(shot.actors[0].path->stopAtEnd);
  expectError(replaced(kRunPath, "      corner_radius: 32\n", "      corner_radius: 32\n      stop_at_end: maybe\n"), 11,
              20, "actors[0].path.stop_at_end", "expected true or false");
}

TEST_F(ShotTest, RunStartSpeedIsAStandOrARunningSpeed) {
  EXPECT_DOUBLE_EQ(load(replaced(kRunPath, "{speed: 4}", "{speed: 0}")).actors[0].startSpeed, 0);
  expectError(replaced(kRunPath, "{speed: 4}", "{speed: 1.5}"), 8, 20, "actors[0].start.speed",
              "1.5 m/s is out of range; allowed: 0 (start from a stand and accelerate) or 2.5–5 m/s");
  expectError(replaced(kRunPath, "{speed: 4}", "{speed: 6}"), 8, 20, "actors[0].start.speed", "or 2.5–5 m/s");
}

TEST_F(ShotTest, RunSpeedKeyNamesTheSupportedRange) {
  expectError(replaced(kRunPath, "{time: 0, speed: 4}", "{time: 0, speed: 8}"), 13, 26,
              "actors[0].choreography[0].speed", "8 m/s is out of range; allowed: 2.5–5 m/s (the speeds the runner supports)");
}

TEST_F(ShotTest, PathOnlyForARunner) {
  expectError(std::string(kMinimal) + "    path: {points: [[0, 0], [1, 0]]}\n", 11, 5, "actors[0].path",
              "unknown key 'path' for a stand actor");
}

TEST_F(ShotTest, PathUnknownKeySuggests) {
  expectError(replaced(kRunPath, "corner_radius:", "corner_radious:"), 10, 7, "actors[0].path.corner_radious",
              "did you mean 'corner_radius'?");
}

TEST_F(ShotTest, PathNeedsTwoPoints) {
  expectError(replaced(kRunPath, kPathPoints, "[[0, 0]]"), 11, 15, "actors[0].path.points",
              "a path needs at least 2 points [x, y], got 1");
}

TEST_F(ShotTest, PathPointIsTwoOrThreeNumbers) {
  expectError(replaced(kRunPath, kPathPoints, "[[0, 0], [20, 0, 6, 1], [20, 20]]"), 11, 24,
              "actors[0].path.points[1]", "expected 2 to 3 numbers, got 4");
}

TEST_F(ShotTest, PathRepeatedPoint) {
  expectError(replaced(kRunPath, kPathPoints, "[[0, 0], [20, 0], [20, 0], [20, 20]]"), 11, 33,
              "actors[0].path.points[2]", "the same point as points[1] [20, 0]; consecutive points must differ");
}

TEST_F(ShotTest, PathDoublingBack) {
  expectError(replaced(kRunPath, kPathPoints, "[[0, 0], [20, 0], [10, 0]]"), 11, 24, "actors[0].path.points[1]",
              "turns back on itself here (a turn of 180°)");
}

TEST_F(ShotTest, PathCornerWithoutARadius) {
  expectError(replaced(kRunPath, "      corner_radius: 32\n", ""), 10, 24, "actors[0].path.points[1]",
              "the path turns 90° here and the corner has no radius: give the path a corner_radius");
}

TEST_F(ShotTest, PathRadiusOnAnEndPoint) {
  expectError(replaced(kRunPath, kPathPoints, "[[0, 0, 3], [20, 0], [20, 20]]"), 11, 23,
              "actors[0].path.points[0][2]", "the first point is not a corner, so it has no radius");
  expectError(replaced(kRunPath, kPathPoints, "[[0, 0], [20, 0], [20, 20, 3]]"), 11, 42,
              "actors[0].path.points[2][2]", "the last point is not a corner");
}

TEST_F(ShotTest, PathRadiusMustBePositive) {
  expectError(replaced(kRunPath, kPathPoints, "[[0, 0], [20, 0, 0], [20, 20]]"), 11, 32,
              "actors[0].path.points[1][2]", "allowed: > 0 m");
  expectError(replaced(kRunPath, "corner_radius: 32", "corner_radius: -32"), 10, 22, "actors[0].path.corner_radius",
              "allowed: > 0 m");
}

TEST_F(ShotTest, PathArcLongerThanItsSegment) {
  // A 90° corner of radius 12 needs 12 m of each segment; the first is 10 m.
  expectError(replaced(replaced(kRunPath, kPathPoints, "[[0, 0], [10, 0], [10, 30]]"), "corner_radius: 32",
                       "corner_radius: 12"),
              11, 24, "actors[0].path.points[1]",
              "the corner's arc (radius 12 m, turn 90°) needs 12 m (R·tan(θ/2)) of the segment to points[0] [0, 0], "
              "which is 10 m long; supported here: radius ≤ 10 m");
}

TEST_F(ShotTest, PathNeighbouringArcsOverlap) {
  // Two 90° corners 8 m apart with radius 6: 6 + 6 > 8 m; the later corner may have 2 m. The
  // geometry is checked before the speed, so radius 6 (too tight at 4 m/s) still reports this.
  expectError(replaced(replaced(kRunPath, kPathPoints, "[[0, 0], [20, 0], [20, 8], [40, 8]]"), "corner_radius: 32",
                       "corner_radius: 6"),
              11, 33,
              "actors[0].path.points[2]",
              "of which the corner at points[1] [20, 0] needs 6 m; supported here: radius ≤ 2 m");
}

TEST_F(ShotTest, PathCornerTooTightForTheSpeed) {
  // v²/R ≤ 0.5 m/s²: at 4 m/s the radius must be at least 32 m (the fixture's, exactly at the limit).
  expectError(replaced(kRunPath, "corner_radius: 32", "corner_radius: 31"), 11, 24, "actors[0].path.points[1]",
              "corner radius 31 m is too tight at 4 m/s (start.speed, the fastest this run asks for): v²/R = 0.516129 "
              "m/s² is more sideways acceleration than the runner holds (0.5 m/s²); supported at 4 m/s: radius ≥ 32 m, "
              "or a run of at most 3.93 m/s for this radius");
  EXPECT_NO_THROW(load(kRunPath));
  // At 4.5 m/s (a later key) the limit is 40.5 m, whatever the speed on the straight before it;
  // the segments are 50 m so that such an arc fits.
  const std::string faster = replaced(replaced(kRunPath, "{time: 8, stop: true}", "{time: 8, speed: 4.5}"), kPathPoints,
                                      "[[0, 0], [50, 0], [50, 50]]");
  expectError(faster, 11, 24, "actors[0].path.points[1]",
              "corner radius 32 m is too tight at 4.5 m/s (choreography[1].speed, the fastest this run asks for): "
              "v²/R = 0.632812 m/s² is more sideways acceleration than the runner holds (0.5 m/s²); supported at 4.5 m/s: "
              "radius ≥ 40.5 m, or a run of at most 4 m/s for this radius");
  expectError(replaced(faster, "corner_radius: 32", "corner_radius: 40.4"), 11, 24, "actors[0].path.points[1]",
              "supported at 4.5 m/s: radius ≥ 40.5 m, or a run of at most 4.49 m/s for this radius");
  EXPECT_NO_THROW(load(replaced(faster, "corner_radius: 32", "corner_radius: 40.5")));
}

// A run on a path asks for at most kRunMaxPathSpeed (4.5 m/s): the runner does not follow a
// path at 5 m/s, straight or not (docs/running.md, round 19). The error is at the speed's line.
TEST_F(ShotTest, PathSpeedAboveWhatTheRunnerFollows) {
  const std::string wide = replaced(replaced(kRunPath, kPathPoints, "[[0, 0], [60, 0], [60, 60]]"), "corner_radius: 32",
                                    "corner_radius: 50");  // 5²/50 = 0.5 m/s²: the corner itself would hold
  const std::string five = replaced(replaced(wide, "{speed: 4}", "{speed: 5}"), "{time: 0, speed: 4}", "{time: 0, speed: 5}");
  expectError(five, 8, 20, "actors[0].start.speed",
              "5 m/s on a path is faster than the runner follows one; supported on a path: 2.5–4.5 m/s (up to 5 m/s "
              "without a path, steered by start.heading and heading keys); beyond_limits: true on the actor loads it "
              "anyway");
  // (A speed key above 4.5 m/s is a change of speed check rejects first, kRunMaxChangingSpeed.)
  EXPECT_NO_THROW(load(replaced(wide, "{time: 8, stop: true}", "{time: 8, speed: 4.5, ramp: 1}")));
  // Without a path, 5 m/s is a steady run.
  EXPECT_NO_THROW(load(replaced(five, "    path:\n      corner_radius: 50\n      points: [[0, 0], [60, 0], [60, 60]]\n", "")));
  EXPECT_NO_THROW(load(replaced(five, "start: {speed: 5}\n", "start: {speed: 5}\n    beyond_limits: true\n")));
}

// beyond_limits: true loads what the runner does not hold (the turn, radius 6 m at 4 m/s;
// a change from 3 to 5 m/s), so that a shot can measure the controller there. The geometry and
// the speed keys' range are still checked; the flag does not change the simulation's inputs.
TEST_F(ShotTest, BeyondLimitsLoadsCornersAndChangesTheRunnerDoesNotHold) {
  const std::string turn = replaced(replaced(kRunPath, "corner_radius: 32", "corner_radius: 6"), "    start: {speed: 4}\n",
                                    "    start: {speed: 4}\n    beyond_limits: true\n");
  const Shot shot = load(turn);
  EXPECT_TRUE(shot.actors.at(0).beyondLimits);
  EXPECT_DOUBLE_EQ(shot.actors.at(0).path->waypoints.at(1).cornerRadius, 6);
  expectError(replaced(kRunPath, "corner_radius: 32", "corner_radius: 6"), 11, 24, "actors[0].path.points[1]",
              "needs radius ≥ 12.5 m); beyond_limits: true on the actor loads it anyway, to measure the runner there (expect falls)");
  EXPECT_NO_THROW(load(replaced(turn, "{time: 8, stop: true}", "{time: 8, speed: 5, ramp: 2}")));  // 4 -> 5 m/s
  EXPECT_FALSE(load(kRunPath).actors.at(0).beyondLimits);
  // Still checked: an arc that does not fit between its neighbours, and a speed out of the run range.
  expectError(replaced(turn, "corner_radius: 6", "corner_radius: 45"), 12, 24, "actors[0].path.points[1]", "needs 45 m");
  expectError(replaced(turn, "{time: 8, stop: true}", "{time: 8, speed: 8}"), 15, 26, "actors[0].choreography[1].speed",
              "out of range");
  // What the simulation reads is the same with and without it (the stage's cache does not change).
  EXPECT_EQ(simInputsCanonical(load(replaced(kRunPath, "    start: {speed: 4}\n", "    start: {speed: 4}\n    beyond_limits: true\n"))),
            simInputsCanonical(load(kRunPath)));
  // Only a runner has limits.
  const std::string stand = "shot: test\nframes: [1, 24]\nfps: 24\nactors:\n  - name: ann\n    model: man\n"
                            "    behaviour: stand\n    beyond_limits: true\n";
  expectError(stand, 8, 5, "actors[0].beyond_limits", "unknown key 'beyond_limits' for a stand actor");
}

TEST_F(ShotTest, PathCornerCheckedAtTheDefaultSpeedUnlessAKeySetsOneAtZero) {
  std::string fromStand = replaced(replaced(kRunPath, "    start: {speed: 4}\n", ""), "corner_radius: 32",
                                   "corner_radius: 12.5");
  // 2.5 m/s from t = 0: 2.5²/12.5 = 0.5 m/s², allowed.
  EXPECT_NO_THROW(load(replaced(fromStand, "{time: 0, speed: 4}", "{time: 0, speed: 2.5}")));
  // Below what even the slowest run holds: 2.5²/0.5 = 12.5 m.
  expectError(replaced(replaced(fromStand, "{time: 0, speed: 4}", "{time: 0, speed: 2.5}"), "corner_radius: 12.5",
                       "corner_radius: 12"),
              10, 24, "actors[0].path.points[1]",
              "corner radius 12 m is too tight at 2.5 m/s (choreography[0].speed, the fastest this run asks for): "
              "v²/R = 0.520833 m/s² is more sideways acceleration than the runner holds (0.5 m/s²); supported at "
              "2.5 m/s: radius ≥ 12.5 m (even at the runner's slowest 2.5 m/s a corner needs radius ≥ 12.5 m)");
  // Until t = 1 the runner runs towards its default 3 m/s: 3²/12.5 = 0.72 m/s², too tight; 3 m/s
  // needs 18 m.
  expectError(replaced(fromStand, "{time: 0, speed: 4}", "{time: 1, speed: 2.5}"), 10, 24, "actors[0].path.points[1]",
              "at 3 m/s (the default run speed until a key sets one");
  expectError(replaced(fromStand, "{time: 0, speed: 4}", "{time: 1, speed: 2.5}"), 10, 24, "actors[0].path.points[1]",
              "v²/R = 0.72 m/s² is more sideways acceleration than the runner holds (0.5 m/s²); supported at 3 m/s: "
              "radius ≥ 18 m, or a run of at most 2.5 m/s for this radius");
  EXPECT_NO_THROW(load(replaced(replaced(fromStand, "{time: 0, speed: 4}", "{time: 1, speed: 2.5}"),
                                "corner_radius: 12.5", "corner_radius: 18")));
}

TEST_F(ShotTest, PathStartTooFarFromTheFirstPoint) {
  expectError(replaced(kRunPath, "start: {speed: 4}", "start: {speed: 4, position: [0, 0.6]}"), 8, 33,
              "actors[0].start.position",
              "the runner starts 0.6 m from its path's first point [0, 0]; allowed: within 0.5 m");
}

TEST_F(ShotTest, PathStartHeadingAgainstThePath) {
  expectError(replaced(kRunPath, "start: {speed: 4}", "start: {speed: 4, heading: 90}"), 8, 32,
              "actors[0].start.heading", "the path sets the heading: the runner starts facing along its first segment, 0 deg");
}

TEST_F(ShotTest, HeadingKeyWithAPath) {
  expectError(replaced(kRunPath, "{time: 0, speed: 4}", "{time: 0, speed: 4, heading: 45}"), 13, 38,
              "actors[0].choreography[0].heading", "this actor has a path, and the path sets the heading");
}

TEST_F(ShotTest, HeadingKeysWithoutAPath) {
  std::string text = replaced(kRunPath, "    path:\n      corner_radius: 32\n      points: [[0, 0], [40, 0], [40, 40]]\n", "");
  const Shot shot = load(replaced(text, "{time: 0, speed: 4}", "{time: 0, speed: 4, heading: 45}"));
  EXPECT_FALSE(shot.actors[0].path);
  EXPECT_NEAR(shot.actors[0].choreography[0].numbers.at("heading"), M_PI / 4, 1e-12);
}

TEST_F(ShotTest, StopIsOnlyTrue) {
  expectError(replaced(kRunPath, "stop: true", "stop: false"), 14, 25, "actors[0].choreography[1].stop",
              "only 'stop: true' is a cue");
}

TEST_F(ShotTest, StopKeySetsNothingElse) {
  expectError(replaced(kRunPath, "{time: 8, stop: true}", "{time: 8, stop: true, speed: 3}"), 14, 38,
              "actors[0].choreography[1].speed", "a stop key sets nothing else");
  expectError(replaced(kRunPath, "{time: 8, stop: true}", "{time: 8, stop: true, ramp: 2}"), 14, 37,
              "actors[0].choreography[1].ramp", "a stop key takes no ramp");
}

TEST_F(ShotTest, NoKeyAfterAStop) {
  expectError(std::string(kRunPath) + "      - {time: 9, speed: 3}\n", 15, 9, "actors[0].choreography[2]",
              "no key may follow a stop (the key at 8 s)");
}

// ---- the sim hash covers the path and the stop ----

TEST_F(ShotTest, CanonicalChangesWithPathAndStop) {
  const std::string base = simInputsCanonical(load(kRunPath));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kRunPath, "corner_radius: 32", "corner_radius: 33"))));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kRunPath, kPathPoints, "[[0, 0], [40, 0], [40, 41]]"))));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kRunPath, kPathPoints, "[[0, 0], [40, 0, 33], [40, 40]]"))));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kRunPath, "      corner_radius: 32\n",
                                                   "      corner_radius: 32\n      stop_at_end: false\n"))));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kRunPath, "{time: 8, stop: true}", "{time: 8.5, stop: true}"))));
  EXPECT_NE(base, simInputsCanonical(load(replaced(kRunPath, "      - {time: 8, stop: true}\n", ""))));
}

TEST_F(ShotTest, CanonicalWithAPathIgnoresRenderOnlyEdits) {
  const std::string base = simInputsCanonical(load(kRunPath));
  EXPECT_EQ(base, simInputsCanonical(load(std::string(kRunPath) +
                                          "camera: {type: tracking, actor: bob}\n"
                                          "render: {samples: 64}\n")));
  // Block style, key order and comments inside the path block.
  EXPECT_EQ(base, simInputsCanonical(load(replaced(kRunPath, "      corner_radius: 32\n      points: [[0, 0], [40, 0], [40, 40]]\n",
                                                   "      points:   # the straight, then the bend\n"
                                                   "        - [0, 0]\n        - [40.0, 0]\n        - [40, 40]\n"
                                                   "      corner_radius: 32.0\n"))));
}

TEST_F(ShotTest, CheckCommandSummarisesARunner) {
  if (!athleticsBuilt()) GTEST_SKIP() << "bin/athletics not built yet";
  // `athletics check` on the YAML: its output, once it has accepted the shot.
  const auto check = [&](const std::string& file, const std::string& yaml) {
    const CommandResult result = runAthletics("check '" + write(file, yaml) + "' --root '" + root_.string() + "'");
    EXPECT_EQ(result.exitCode, 0) << result.errors;
    return result.output;
  };
  const std::string output = check("shot.yaml", kRunPath);
  EXPECT_NE(output.find("\n  bob: run at 4 m/s; path 66.3 m, 1 corner, tightest radius 32 m (holds up to 4 m/s);"
                        " stops at 8 s or at the end of the path, whichever comes first\n"),
            std::string::npos)
      << output;
  // A wide corner would hold faster than the runner follows a path: the summary says that speed.
  const std::string wide = check("wide.yaml", replaced(replaced(kRunPath, kPathPoints, "[[0, 0], [60, 0], [60, 60]]"),
                                                       "corner_radius: 32", "corner_radius: 50"));
  EXPECT_NE(wide.find("tightest radius 50 m (holds up to 4.5 m/s)"), std::string::npos) << wide;
  // Beyond the limits: the summary says so.
  const std::string tight = check("tight.yaml", replaced(replaced(kRunPath, "corner_radius: 32", "corner_radius: 6"),
                                                         "    start: {speed: 4}\n", "    start: {speed: 4}\n    beyond_limits: true\n"));
  EXPECT_NE(tight.find("tightest radius 6 m (holds up to 1.73 m/s); beyond_limits: corners and changes of speed "
                       "are not held to what the runner holds;"),
            std::string::npos)
      << tight;
}

}  // namespace
}  // namespace athletics
