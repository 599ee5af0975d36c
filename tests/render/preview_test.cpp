// Previews: the tone curve, the contact sheet layout, and runPreview on rendered frames.
#include "preview.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "athletics/errors.hpp"
#include "athletics/render.hpp"
#include "render_test_support.hpp"

namespace athletics::render {
namespace {

namespace fs = std::filesystem;

TEST(Preview, ToneMapIsMonotoneFromBlackToWhiteAndRollsHighlightsOff) {
  EXPECT_EQ(toneMap(0, 1), 0);
  EXPECT_EQ(toneMap(-1, 1), 0);
  EXPECT_EQ(toneMap(1e6f, 1), 255);
  EXPECT_EQ(toneMap(std::numeric_limits<float>::infinity(), 1), 255);
  int previous = 0;
  for (float x = 0; x < 16; x += 0.01f) {
    const int v = toneMap(x, 1);
    EXPECT_GE(v, previous) << x;
    previous = v;
  }
  // Mid grey lands mid-scale; 2x the radiance is one stop of exposure.
  EXPECT_GT(toneMap(0.18f, 1), 90);
  EXPECT_LT(toneMap(0.18f, 1), 150);
  EXPECT_EQ(toneMap(0.36f, 1), toneMap(0.18f, 2));
  EXPECT_LT(toneMap(4, 1), 255);  // not clipped yet
}

TEST(Preview, ContactSheetLaysThumbnailsOutInRowsInFrameOrder) {
  std::vector<RgbImage> frames;
  for (int k = 0; k < 5; ++k) {
    RgbImage f;
    f.width = 64;
    f.height = 32;
    f.pixels.assign(64 * 32 * 3, uint8_t(40 * k + 10));
    frames.push_back(f);
  }
  const RgbImage sheet = contactSheet(frames, 3, 16);
  EXPECT_EQ(sheet.width, 2 + 3 * (16 + 2));
  EXPECT_EQ(sheet.height, 2 + 2 * (8 + 2));
  EXPECT_EQ(sheet.at(2 + 8, 2 + 4).r, 10);                 // frame 0, top left
  EXPECT_EQ(sheet.at(2 + 2 * 18 + 8, 2 + 4).r, 90);        // frame 2, top right
  EXPECT_EQ(sheet.at(2 + 18 + 8, 2 + 10 + 4).r, 170);      // frame 4, second row
  EXPECT_EQ(sheet.at(2 + 2 * 18 + 8, 2 + 10 + 4).r, 40);   // no frame 5: background
  EXPECT_EQ(sheet.at(0, 0).r, 40);
}

TEST(Preview, WritesAPngPerFrameAndAContactSheetAndNamesAMissingFrame) {
  const std::string dir = testing_support::renderTempDir("preview");
  const Shot shot = testing_support::tinyShot();
  RenderConfig render;
  render.projectRoot = ATHLETICS_SOURCE_DIR;
  render.simCachePath = dir + "/sim.h5";
  render.outputDir = dir + "/renders";
  render.width = 24;
  render.height = 12;
  render.samplesPerPixel = 1;
  writeSimCache(render.simCachePath, testing_support::glidingRecording(shot));
  render.firstFrame = render.lastFrame = shot.firstFrame;
  runRender(shot, render);

  PreviewConfig preview;
  preview.framesDir = render.outputDir;
  preview.outputDir = dir + "/preview";
  preview.mp4 = false;
  EXPECT_THROW(runPreview(shot, preview), InputError);  // the other frames are not rendered
  preview.firstFrame = preview.lastFrame = shot.firstFrame;
  const PreviewResult result = runPreview(shot, preview);
  ASSERT_EQ(result.pngs.size(), 1u);
  EXPECT_TRUE(fs::exists(result.pngs[0]));
  EXPECT_EQ(fs::path(result.pngs[0]).filename(), "tiny.0011.png");
  EXPECT_TRUE(fs::exists(result.contactSheet));
  EXPECT_TRUE(result.mp4.empty());
}

}  // namespace
}  // namespace athletics::render
