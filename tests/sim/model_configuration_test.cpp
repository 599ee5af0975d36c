// The controlled-DOF configurations of the paper's Figure 2 (assets/models/configurations.yaml)
// on both models, as model descriptions and as Simbody systems.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "athletics/errors.hpp"
#include "athletics/shot.hpp"
#include "athletics/sim.hpp"
#include "model/human_system.hpp"
#include "model/model_description.hpp"

namespace athletics::sim {
namespace {

const std::string kRoot = ATHLETICS_SOURCE_DIR;
const std::string kConfigurations = kRoot + "/assets/models/configurations.yaml";

ModelDescription configured(const std::string& model, const std::string& configuration) {
  ModelDescription description = loadModelDescription(kRoot + "/assets/models/" + model + "/model.yaml");
  if (!configuration.empty()) applyConfiguration(description, kConfigurations, configuration);
  return description;
}

struct Expected {
  const char* model;
  const char* configuration;
  int segments, dofs;
};

class Configuration : public ::testing::TestWithParam<Expected> {};

// Figure 2: runner 17 segments / 30 DOF, gymnast 15 / 30, bicyclist 15 / 22.
TEST_P(Configuration, HasTheSegmentsAndDofOfFigure2) {
  const Expected& expected = GetParam();
  const ModelDescription model = configured(expected.model, expected.configuration);
  EXPECT_EQ(model.segmentCount(), expected.segments);
  EXPECT_EQ(model.dofCount(), expected.dofs);
}

INSTANTIATE_TEST_SUITE_P(Figure2, Configuration,
                         ::testing::Values(Expected{"man", "", 17, 30}, Expected{"man", "runner", 17, 30},
                                           Expected{"man", "gymnast", 15, 30 - 2}, Expected{"man", "bicyclist", 15, 22},
                                           Expected{"woman", "", 15, 30}, Expected{"woman", "gymnast", 15, 30},
                                           Expected{"woman", "bicyclist", 15, 22}),
                         [](const ::testing::TestParamInfo<Expected>& info) {
                           return std::string(info.param.model) + "_" +
                                  (*info.param.configuration ? info.param.configuration : "whole");
                         });

TEST(Configuration, BicyclistKeepsOnlyPitchAtNeckHipsAndAnkles) {
  const ModelDescription model = configured("woman", "bicyclist");
  for (const SegmentDescription& segment : model.segments) {
    const std::string& joint = segment.joint.name;
    if (joint == "neck" || joint.rfind("hip_", 0) == 0 || joint.rfind("ankle_", 0) == 0) {
      ASSERT_EQ(segment.joint.dofs.size(), 1u) << joint;
      EXPECT_EQ(segment.joint.dofs[0].axis[1], 1.0) << joint << " keeps its pitch axis";
    }
  }
}

TEST(Configuration, RunnerNeedsTwoPartFeet) {
  try {
    configured("woman", "runner");
    FAIL() << "the woman's one-piece feet cannot be the runner's";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("toes_l"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("configurations.yaml:"), std::string::npos) << error.what();
  }
}

TEST(Configuration, UnknownConfigurationIsAnInputError) {
  EXPECT_THROW(configured("man", "unicyclist"), InputError);
  // And in a shot, located, with the allowed names.
  const std::string path = (std::filesystem::temp_directory_path() / "unknown_configuration.yaml").string();
  std::ofstream(path) << "shot: bad\nframes: [1, 24]\nfps: 24\n"
                         "actors:\n  - name: ben\n    model: man\n    configuration: bicycler\n    behaviour: stand\n";
  try {
    loadShot(path, kRoot);
    FAIL() << "an unknown configuration was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path + ":7:20: actors[0].configuration"), std::string::npos) << message;
    EXPECT_NE(message.find("bicyclist"), std::string::npos) << message;
  }
  std::filesystem::remove(path);
}

// As a Simbody system: welded toes move with the foot, locked DOF are not servoed, and the
// gymnast-configured man still stands (his feet are one piece now).
TEST(Configuration, ConfiguredManStands) {
  const std::string path = (std::filesystem::temp_directory_path() / "configured_man.yaml").string();
  std::ofstream(path) << "shot: configured\nframes: [1, 48]\nfps: 24\n"
                         "actors:\n  - {name: ben, model: man, configuration: gymnast, behaviour: stand}\n";
  const Shot shot = loadShot(path, kRoot);
  ASSERT_EQ(shot.actors[0].configuration, "gymnast");
  ShotSystem system(shot, kRoot);
  EXPECT_EQ(system.actors()[0].dofs.size(), 28u);
  EXPECT_EQ(system.actors()[0].jointNames.size(), 14u);
  SimConfig config;
  config.projectRoot = kRoot;
  const SimRecording recording = runSimulation(shot, config);
  EXPECT_NEAR(recording.time.back(), 2.0, 1e-9);
  EXPECT_EQ(recording.actors[0].joints.size(), 14u);
  // The configuration is an input of the sim stage: without it the hash differs.
  Shot whole = shot;
  whole.actors[0].configuration.clear();
  EXPECT_NE(simInputHash(whole, kRoot), simInputHash(shot, kRoot));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace athletics::sim
