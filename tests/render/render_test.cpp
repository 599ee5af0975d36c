// The render stage end to end through runRender, on a synthetic sim cache.
#include "athletics/render.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "athletics/errors.hpp"
#include "exr_output.hpp"
#include "render_test_support.hpp"

namespace athletics {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

struct Fixture {
  std::string dir, cache, out;
  Shot shot = tinyShot();
  RenderConfig config;
  explicit Fixture(const std::string& name, const SimRecording* recording = nullptr) {
    dir = renderTempDir(name);
    cache = dir + "/sim.h5";
    out = dir + "/renders";
    writeSimCache(cache, recording ? *recording : glidingRecording(shot));
    config.projectRoot = ATHLETICS_SOURCE_DIR;
    config.simCachePath = cache;
    config.outputDir = out;
  }
};

TEST(RenderStage, WritesOneExrPerFrameNamedByTheShotsFrameNumbers) {
  Fixture f("frames");
  const RenderResult result = runRender(f.shot, f.config);
  ASSERT_EQ(result.written.size(), 3u);
  for (int frame = 11; frame <= 13; ++frame) EXPECT_TRUE(fs::exists(framePath(f.out, "tiny", frame))) << frame;
  EXPECT_EQ(framePath(f.out, "tiny", 12), f.out + "/tiny.0012.exr");

  render::FrameInfo info;
  const render::FrameImage image = render::readFrameExr(framePath(f.out, "tiny", 12), &info);
  EXPECT_EQ(info.shot, "tiny");
  EXPECT_EQ(info.frame, 12);
  EXPECT_NEAR(info.time, 1 / 24.0, 1e-12);  // (frame − first) / fps
  EXPECT_EQ(info.samplesPerPixel, 4);
  EXPECT_NE(info.idTable.find("1 ground\n"), std::string::npos);
  EXPECT_NE(info.idTable.find(" ann/pelvis\n"), std::string::npos);
  // The athlete is in the picture: some pixel's id is one of her segments (id ≥ 2).
  int athletePixels = 0;
  for (float id : image.id) athletePixels += id >= 2;
  EXPECT_GT(athletePixels, 20);
  for (float v : image.rgba) EXPECT_TRUE(std::isfinite(v));
}

TEST(RenderStage, SkipsFramesWhoseInputsAreUnchangedAndRerendersWhenTheCameraMoves) {
  Fixture f("incremental");
  f.config.firstFrame = f.config.lastFrame = 12;
  ASSERT_EQ(runRender(f.shot, f.config).written.size(), 1u);
  render::FrameInfo before;
  const render::FrameImage first = render::readFrameExr(framePath(f.out, "tiny", 12), &before);

  const RenderResult again = runRender(f.shot, f.config);
  EXPECT_TRUE(again.written.empty());
  EXPECT_EQ(again.skipped.size(), 1u);

  // Forced: the same pixels (deterministic samplers), though the render time differs.
  f.config.force = true;
  ASSERT_EQ(runRender(f.shot, f.config).written.size(), 1u);
  const render::FrameImage forced = render::readFrameExr(framePath(f.out, "tiny", 12));
  EXPECT_EQ(first.rgba, forced.rgba);
  EXPECT_EQ(first.id, forced.id);

  f.config.force = false;
  f.shot.camera.position[0] += 0.5;
  EXPECT_EQ(runRender(f.shot, f.config).written.size(), 1u);
  render::FrameInfo after;
  render::readFrameExr(framePath(f.out, "tiny", 12), &after);
  EXPECT_NE(before.inputHash, after.inputHash);
  EXPECT_NEAR(after.cameraPosition[0], 3.5, 1e-12);
}

void expectInputErrorAndNoFrames(Fixture& f, const std::string& mention) {
  try {
    runRender(f.shot, f.config);
    ADD_FAILURE() << "expected an InputError mentioning " << mention;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(mention), std::string::npos) << error.what();
  }
  if (fs::exists(f.out))
    for (const auto& entry : fs::directory_iterator(f.out)) ADD_FAILURE() << "left " << entry.path();
}

// --resolution / --samples: the overrides are used and hashed, so a preview frame is not taken
// for the shot's own, and rendering at the shot's settings afterwards re-renders it.
TEST(RenderStage, ResolutionAndSampleOverridesAreUsedAndPartOfTheHash) {
  Fixture f("overrides");
  f.config.firstFrame = f.config.lastFrame = 12;
  f.config.width = 20;
  f.config.height = 10;
  f.config.samplesPerPixel = 1;
  ASSERT_EQ(runRender(f.shot, f.config).written.size(), 1u);
  render::FrameInfo info;
  const render::FrameImage image = render::readFrameExr(framePath(f.out, "tiny", 12), &info);
  EXPECT_EQ(image.width, 20);
  EXPECT_EQ(image.height, 10);
  EXPECT_EQ(info.samplesPerPixel, 1);
  EXPECT_EQ(runRender(f.shot, f.config).skipped.size(), 1u);
  f.config.width = f.config.height = f.config.samplesPerPixel = 0;
  EXPECT_EQ(runRender(f.shot, f.config).written.size(), 1u);
  EXPECT_EQ(render::readFrameExr(framePath(f.out, "tiny", 12)).width, f.shot.render.width);
}

TEST(RenderStage, RejectsACacheOfAnotherShot) {
  Shot other = tinyShot();
  other.name = "other";
  const SimRecording recording = glidingRecording(other);
  Fixture f("othershot", &recording);
  expectInputErrorAndNoFrames(f, "of shot 'other'");
}

TEST(RenderStage, RejectsNonFiniteTransformsNamingTheBodyAndTime) {
  SimRecording recording = glidingRecording(tinyShot());
  recording.actors[0].bodies[3].position[3 * 10 + 1] = std::numeric_limits<double>::quiet_NaN();
  Fixture f("nan", &recording);
  expectInputErrorAndNoFrames(f, "actors/ann/bodies/" + recording.actors[0].bodies[3].name + ": non-finite transform at t = 0.0417");
}

TEST(RenderStage, RejectsFramesOutsideTheShot) {
  Fixture f("range");
  f.config.firstFrame = 5;
  f.config.lastFrame = 12;
  expectInputErrorAndNoFrames(f, "not within the shot's frames 11-13");
}

TEST(RenderStage, RejectsAMissingPropMeshAndAnEmptyOneNamingTheFile) {
  Fixture f("props");
  Prop prop;
  prop.name = "crate";
  prop.asset = f.dir + "/missing.obj";
  f.shot.environment.props = {prop};
  expectInputErrorAndNoFrames(f, f.dir + "/missing.obj");

  std::ofstream(f.dir + "/points.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  f.shot.environment.props[0].asset = f.dir + "/points.obj";
  expectInputErrorAndNoFrames(f, f.dir + "/points.obj");
}

// Golden image: a tiny frame against tests/render/golden/tiny.0012.exr, with tolerances that
// allow other compilers' float rounding but not a changed integrator. Regenerate with
// ATHLETICS_UPDATE_GOLDEN=1 after an intended change (and bump kRenderFormatVersion).
TEST(RenderStage, TinyFrameMatchesTheGoldenImage) {
  Fixture f("golden");
  f.config.firstFrame = f.config.lastFrame = 12;
  runRender(f.shot, f.config);
  const std::string rendered = framePath(f.out, "tiny", 12);
  const std::string golden = std::string(ATHLETICS_SOURCE_DIR) + "/tests/render/golden/tiny.0012.exr";
  if (std::getenv("ATHLETICS_UPDATE_GOLDEN")) fs::copy_file(rendered, golden, fs::copy_options::overwrite_existing);
  const render::FrameImage a = render::readFrameExr(rendered), b = render::readFrameExr(golden);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  double sum = 0, worst = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    const double d = std::abs(a.rgba[i] - b.rgba[i]);
    sum += d;
    worst = std::max(worst, d);
  }
  EXPECT_LT(sum / a.rgba.size(), 2e-3) << "mean |difference| of RGBA";
  EXPECT_LT(worst, 0.1) << "largest |difference| of one RGBA value";
  size_t idMismatches = 0;
  for (size_t i = 0; i < a.id.size(); ++i) idMismatches += a.id[i] != b.id[i];
  EXPECT_LE(idMismatches, a.id.size() / 100) << "pixels whose object id differs";
}

}  // namespace
}  // namespace athletics
