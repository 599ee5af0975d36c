#include "materials.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "athletics/errors.hpp"
#include "render_test_support.hpp"

namespace athletics::render {
namespace {

TEST(Materials, TheProjectsMaterialsCoverTheAthletesAndTheFloor) {
  const MaterialLibrary library = loadMaterials(std::string(ATHLETICS_SOURCE_DIR) + "/assets/materials");
  auto name = [&](const std::string& object) { return library.materials[library.lookup(object)].name; };
  EXPECT_EQ(name("ground"), "gym_floor");
  EXPECT_EQ(name("ann/torso"), "leotard");
  EXPECT_EQ(name("ann/head"), "skin");
  EXPECT_EQ(name("ann/foot_l"), "shoe");
  EXPECT_EQ(name("prop:crate"), "prop_wood");
}

TEST(Materials, RulesMayNameMaterialsOfLaterFilesAndUnknownKeysAreLocated) {
  const std::string dir = testing_support::renderTempDir("materials");
  std::ofstream(dir + "/a.yaml") << "assign:\n  - {objects: \"x/*\", material: red}\n";
  std::ofstream(dir + "/b.yaml") << "materials:\n  red: {albedo: [0.8, 0.1, 0.1], roughness: 0.4}\n";
  const MaterialLibrary library = loadMaterials(dir);
  EXPECT_EQ(library.materials[library.lookup("x/y")].name, "red");
  EXPECT_EQ(library.lookup("other"), 0);  // the grey default

  std::ofstream(dir + "/b.yaml") << "materials:\n  red: {albedo: [0.8, 0.1, 0.1], roughnes: 0.4}\n";
  try {
    loadMaterials(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, dir + "/b.yaml");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("unknown key 'roughnes'"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/b.yaml") << "materials:\n  red: {albedo: [1.8, 0.1, 0.1]}\n";
  EXPECT_THROW(loadMaterials(dir), InputError);
}

}  // namespace
}  // namespace athletics::render
