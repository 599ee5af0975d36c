// sim/src/model/model_description.cpp: the committed models load with the right structure and
// the mesh mass properties; a hand-broken model.yaml fails with its file and line.
#include "model/model_description.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "athletics/errors.hpp"
#include "athletics/mesh.hpp"
#include "sim_test_support.hpp"

namespace athletics::sim {
namespace {

namespace fs = std::filesystem;
using testing_support::readText;
using testing_support::sourceDir;

std::string modelYaml(const std::string& model) { return sourceDir() + "/assets/models/" + model + "/model.yaml"; }

const ModelDescription& model(const std::string& name) {
  static std::map<std::string, ModelDescription> cache;
  auto found = cache.find(name);
  if (found == cache.end()) found = cache.emplace(name, loadModelDescription(modelYaml(name))).first;
  return found->second;
}

struct Expected {
  const char* name;
  std::size_t segments;
  int dofs;
  double minMass, maxMass;  // kg
};

class RealModel : public ::testing::TestWithParam<Expected> {};

TEST_P(RealModel, SegmentAndDofCounts) {
  const Expected& expected = GetParam();
  const ModelDescription& m = model(expected.name);
  EXPECT_EQ(m.name, expected.name);
  EXPECT_EQ(m.segments.size(), expected.segments);
  EXPECT_EQ(m.dofCount(), expected.dofs);
  EXPECT_EQ(m.segments[0].name, "pelvis");
  EXPECT_EQ(m.segments[0].parent, -1);
  EXPECT_TRUE(m.segments[0].joint.dofs.empty());
  std::set<std::string> dofNames;
  for (std::size_t s = 1; s < m.segments.size(); ++s) {
    const SegmentDescription& segment = m.segments[s];
    EXPECT_GE(segment.parent, 0) << segment.name;
    EXPECT_LT(segment.parent, static_cast<int>(s)) << segment.name << ": parents come before children";
    EXPECT_GE(segment.joint.dofs.size(), 1u) << segment.name;
    EXPECT_LE(segment.joint.dofs.size(), 3u) << segment.name;
    for (const DofDescription& dof : segment.joint.dofs) {
      EXPECT_TRUE(dofNames.insert(dof.name).second) << "duplicate DOF " << dof.name;
      EXPECT_NEAR(std::abs(dof.axis[0]) + std::abs(dof.axis[1]) + std::abs(dof.axis[2]), 1.0, 1e-12) << dof.name;
      EXPECT_LT(dof.minRad, dof.maxRad) << dof.name;
      EXPECT_GT(dof.torqueLimit, 0) << dof.name;
      EXPECT_GT(dof.kp, 0) << dof.name;
    }
  }
  EXPECT_EQ(m.segmentIndex("torso"), 1);
  EXPECT_EQ(m.segmentIndex("tail"), -1);
  // model.yaml and one mesh per segment feed the sim stage's input hash.
  ASSERT_EQ(m.sourceFiles.size(), m.segments.size() + 1);
  EXPECT_EQ(m.sourceFiles[0], fs::absolute(modelYaml(expected.name)).string());
  for (const std::string& file : m.sourceFiles) EXPECT_TRUE(fs::exists(file)) << file;
}

TEST_P(RealModel, DegreesAreConvertedToRadians) {
  const ModelDescription& m = model(GetParam().name);
  const int knee = m.segmentIndex("shank_l");
  ASSERT_GE(knee, 0);
  const DofDescription& dof = m.segments[knee].joint.dofs.at(0);
  EXPECT_EQ(dof.name, "knee_l_pitch");
  EXPECT_NEAR(dof.minRad, 0.0, 1e-12);
  EXPECT_NEAR(dof.maxRad, 150 * M_PI / 180, 1e-12);  // `max: 150` in both model.yaml files
  EXPECT_EQ(dof.axis, (Vec3d{0, 1, 0}));
  const int upperArm = m.segmentIndex("upper_arm_l");
  ASSERT_GE(upperArm, 0);
  EXPECT_EQ(m.segments[upperArm].joint.dofs.at(2).axis, (Vec3d{0, 0, -1}));  // shoulder yaw about -z
}

TEST_P(RealModel, MassesAreTheMeshMassProperties) {
  const Expected& expected = GetParam();
  const ModelDescription& m = model(expected.name);
  // The generator writes "# computed: mass M kg" after each segment (4 decimals).
  const std::string text = readText(modelYaml(expected.name));
  const std::regex computed(R"(# computed: mass ([0-9.]+) kg)");
  std::vector<double> written;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), computed); it != std::sregex_iterator(); ++it)
    written.push_back(std::stod((*it)[1]));
  ASSERT_EQ(written.size(), m.segments.size());

  double sum = 0;
  for (std::size_t s = 0; s < m.segments.size(); ++s) {
    const SegmentDescription& segment = m.segments[s];
    const MassProperties mesh = computeMassProperties(loadTriangleMesh(segment.meshPath), segment.density);
    EXPECT_DOUBLE_EQ(segment.massProperties.mass, mesh.mass) << segment.name;
    EXPECT_NEAR(segment.massProperties.volume * segment.density, segment.massProperties.mass, 1e-9) << segment.name;
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(segment.massProperties.centerOfMass[i], mesh.centerOfMass[i]) << segment.name;
    for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(segment.massProperties.inertiaAboutCom[i], mesh.inertiaAboutCom[i]) << segment.name;
    EXPECT_NEAR(segment.massProperties.mass, written[s], 5.1e-5) << segment.name;
    EXPECT_GT(segment.massProperties.mass, 0.05) << segment.name;
    sum += segment.massProperties.mass;
  }
  EXPECT_NEAR(m.totalMass, sum, 1e-9);
  EXPECT_GE(m.totalMass, expected.minMass);
  EXPECT_LE(m.totalMass, expected.maxMass);
}

TEST_P(RealModel, FootContactsTouchTheGround) {
  const ModelDescription& m = model(GetParam().name);
  std::set<std::string> names;
  int onGround = 0;
  for (const ContactSphere& sphere : m.contacts) {
    EXPECT_TRUE(names.insert(sphere.name).second) << "duplicate contact " << sphere.name;
    ASSERT_GE(sphere.segment, 0);
    EXPECT_EQ(sphere.name.rfind(m.segments[sphere.segment].name, 0), 0u) << sphere.name << " is prefixed with its segment";
    EXPECT_GT(sphere.radius, 0);
    if (std::abs(sphere.center[2] - sphere.radius) < 1e-4) ++onGround;
  }
  EXPECT_EQ(onGround, 10);  // heel, ball (medial, lateral) and toe tip, per foot
}

INSTANTIATE_TEST_SUITE_P(Models, RealModel,
                         ::testing::Values(Expected{"man", 17, 30, 65, 80}, Expected{"woman", 15, 30, 45, 55}),
                         [](const ::testing::TestParamInfo<Expected>& info) { return std::string(info.param.name); });

TEST(ModelDescription, TheWomanHasTwoDofAnklesAndTheManToes) {
  const ModelDescription& woman = model("woman");
  const ModelDescription& man = model("man");
  EXPECT_EQ(woman.segments[woman.segmentIndex("foot_l")].joint.dofs.size(), 2u);
  EXPECT_EQ(man.segments[man.segmentIndex("foot_l")].joint.dofs.size(), 1u);
  EXPECT_EQ(woman.segmentIndex("toes_l"), -1);
  ASSERT_GE(man.segmentIndex("toes_l"), 0);
  EXPECT_EQ(man.segments[man.segmentIndex("toes_l")].parent, man.segmentIndex("foot_l"));
}

// A copy of the woman's model.yaml in a temp folder (meshes linked), with one edit.
class BrokenModel : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing_support::simTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directory_symlink(sourceDir() + "/assets/models/woman/meshes", dir_ / "meshes");
    original_ = readText(modelYaml("woman"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Replaces the first occurrence of `from`; returns the 1-based line it is on.
  int edit(const std::string& from, const std::string& to) {
    const std::size_t at = original_.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at == std::string::npos) return -1;
    std::string text = original_;
    text.replace(at, from.size(), to);
    testing_support::writeText(path(), text);
    return 1 + static_cast<int>(std::count(original_.begin(), original_.begin() + at, '\n'));
  }
  std::string path() const { return (dir_ / "model.yaml").string(); }

  // Loads the edited copy; expects an InputError at `line` whose message contains `words`.
  void expectError(int line, const std::string& keyPath, const std::string& words) {
    try {
      loadModelDescription(path());
      ADD_FAILURE() << "no error for the edit (expected line " << line << ": " << words << ")";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(error.where().file, path()) << message;
      EXPECT_EQ(error.where().line, line) << message;
      EXPECT_GT(error.where().column, 0) << message;
      EXPECT_EQ(message.rfind(path() + ":" + std::to_string(line) + ":", 0), 0u) << message;
      EXPECT_NE(error.keyPath().find(keyPath), std::string::npos) << "key path '" << error.keyPath() << "'";
      EXPECT_NE(message.find(words), std::string::npos) << message;
    }
  }

  fs::path dir_;
  std::string original_;
};

TEST_F(BrokenModel, UneditedCopyLoads) {
  edit("name: woman", "name: woman");
  const ModelDescription copy = loadModelDescription(path());
  EXPECT_EQ(copy.segments.size(), 15u);
  EXPECT_DOUBLE_EQ(copy.totalMass, model("woman").totalMass);
}

// One hand edit of model.yaml and the error it must give: at the edited line (plus
// `lineOffset`), naming `keyPath`, saying `words`.
struct Breakage {
  const char* name;
  const char* from;
  const char* to;
  int lineOffset;
  const char* keyPath;
  const char* words;
};

class BrokenModelCase : public BrokenModel, public ::testing::WithParamInterface<Breakage> {};

TEST_P(BrokenModelCase, FailsWithFileAndLine) {
  const Breakage& b = GetParam();
  expectError(edit(b.from, b.to) + b.lineOffset, b.keyPath, b.words);
}

INSTANTIATE_TEST_SUITE_P(
    Edits, BrokenModelCase,
    ::testing::Values(
        Breakage{"BadAxis", "{name: waist_pitch, axis: y,", "{name: waist_pitch, axis: w,", 0,
                 "segments[1].joint.dofs[1].axis", "'w' is not an axis"},
        Breakage{"MinGreaterThanMax", "{name: knee_l_pitch, axis: y, min: 0, max: 150",
                 "{name: knee_l_pitch, axis: y, min: 160, max: 150", 0, "joint.dofs[0]", "min is greater than max"},
        Breakage{"UnknownParent", "parent: upper_arm_l", "parent: upper_arm_x", 0, ".parent",
                 "'upper_arm_x' is not an earlier segment"},
        // shank_l's parent named as a later segment: parents must come first.
        Breakage{"ParentAfterChild", "parent: thigh_l", "parent: foot_r", 0, ".parent", "'foot_r' is not an earlier segment"},
        // Removing torso's `density:` line: the error points at the torso's mapping, a line up.
        Breakage{"MissingKey", "    mesh: meshes/torso.obj\n    density: 920\n", "    mesh: meshes/torso.obj\n", -1,
                 "segments[1]", "missing required key 'density'"},
        Breakage{"MissingDofGain", "torque_limit: 34.5, kp: 33.1922, kd: 3.3192}", "torque_limit: 34.5, kp: 33.1922}", 0,
                 "segments[2].joint.dofs[0]", "missing required key 'kd'"},
        Breakage{"NotANumber", "torque_limit: 172.4, kp: 184.5281", "torque_limit: strong, kp: 184.5281", 0,
                 "torque_limit", "expected a number"},
        Breakage{"UnknownContactSegment", "segment: hand_l,", "segment: hand_q,", 0, "contacts[10].segment",
                 "unknown segment 'hand_q'"}),
    [](const ::testing::TestParamInfo<Breakage>& info) { return std::string(info.param.name); });

TEST_F(BrokenModel, MissingFileNamesTheFile) {
  try {
    loadModelDescription((dir_ / "absent.yaml").string());
    ADD_FAILURE() << "no error for a missing model.yaml";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, (dir_ / "absent.yaml").string());
    EXPECT_NE(std::string(error.what()).find("not found"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace athletics::sim
