// Frames written by writeFrameExr read back through OpenEXR, channel by channel.
#include "exr_output.hpp"

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfStringAttribute.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "athletics/errors.hpp"
#include "render_test_support.hpp"

namespace athletics::render {
namespace {

TEST(ExrOutput, EveryChannelAndAttributeReadsBack) {
  const std::string dir = testing_support::renderTempDir("exr");
  FrameImage image;
  image.resize(7, 5);
  for (size_t i = 0; i < 35; ++i) {
    for (int c = 0; c < 4; ++c) image.rgba[4 * i + c] = 0.25f * c + 0.5f;  // exact in half
    image.depth[i] = 1.5f + 0.001f * i;
    for (int c = 0; c < 3; ++c) {
      image.normal[3 * i + c] = 0.1f * c - 0.3f + 1e-4f * i;
      image.position[3 * i + c] = 10.0f * c + 0.123456f * i;
    }
    image.id[i] = float(i % 4);
  }
  FrameInfo info;
  info.shot = "tiny";
  info.frame = 42;
  info.time = 1.25;
  info.samplesPerPixel = 16;
  info.renderSeconds = 0.5;
  info.cameraPosition = {1, 2, 3};
  info.cameraTarget = {0, 0, 1};
  info.fovDeg = 35;
  info.idTable = "0 none\n1 ground\n";
  info.inputHash = std::string(64, 'c');
  const std::string path = dir + "/tiny.0042.exr";
  writeFrameExr(path, image, info);

  FrameInfo back;
  const FrameImage read = readFrameExr(path, &back);
  EXPECT_EQ(read.width, 7);
  EXPECT_EQ(read.height, 5);
  EXPECT_EQ(read.rgba, image.rgba);
  EXPECT_EQ(read.depth, image.depth);
  EXPECT_EQ(read.normal, image.normal);
  EXPECT_EQ(read.position, image.position);
  EXPECT_EQ(read.id, image.id);
  EXPECT_EQ(back.shot, "tiny");
  EXPECT_EQ(back.frame, 42);
  EXPECT_EQ(back.time, 1.25);
  EXPECT_EQ(back.samplesPerPixel, 16);
  EXPECT_EQ(back.cameraPosition, info.cameraPosition);
  EXPECT_EQ(back.cameraTarget, info.cameraTarget);
  EXPECT_EQ(back.fovDeg, 35);
  EXPECT_EQ(back.idTable, info.idTable);
  std::string hash;
  ASSERT_TRUE(readFrameInputHash(path, hash));
  EXPECT_EQ(hash, info.inputHash);

  // The file itself: half colour, float data, ZIP, and no temporary left beside it.
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);
  EXPECT_EQ(file.header().channels().findChannel("R")->type, Imf::HALF);
  EXPECT_EQ(file.header().channels().findChannel("Z")->type, Imf::FLOAT);
  EXPECT_EQ(file.header().channels().findChannel("P.X")->type, Imf::FLOAT);
  EXPECT_EQ(file.header().channels().findChannel("id")->type, Imf::FLOAT);
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1u);
}

TEST(ExrOutput, ATruncatedFileHasNoTrustedHashAndDoesNotRead) {
  const std::string dir = testing_support::renderTempDir("exr_truncated");
  FrameImage image;
  image.resize(64, 64);
  FrameInfo info;
  info.inputHash = "abc";
  const std::string path = dir + "/f.exr";
  writeFrameExr(path, image, info);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 40);
  std::string hash;
  EXPECT_FALSE(readFrameInputHash(path, hash));
  EXPECT_THROW(readFrameExr(path), InputError);
  EXPECT_FALSE(readFrameInputHash(dir + "/missing.exr", hash));
}

// The id table and input manifest of a real shot run to kilobytes; ffmpeg 5.1's EXR reader loses
// its place after any attribute over 255 bytes, so they are split and must join up again.
TEST(ExrOutput, LongHeaderTextsAreSplitIntoShortAttributesAndJoinAgain) {
  const std::string dir = testing_support::renderTempDir("exr_long");
  FrameImage image;
  image.resize(40, 20);
  FrameInfo info;
  for (int i = 0; i < 60; ++i) info.idTable += std::to_string(i) + " woman/segment_" + std::to_string(i) + "\n";
  for (int i = 0; i < 40; ++i)
    info.inputManifest += "file:assets/models/woman/meshes/part" + std::to_string(i) + ".obj\t" + std::string(64, 'a') + "\n";
  info.inputManifest += "file:" + std::string(600, 'x') + "\t" + std::string(64, 'b') + "\n";  // one line over 255
  info.inputHash = std::string(64, 'c');
  const std::string path = dir + "/long.0001.exr";
  writeFrameExr(path, image, info);

  FrameInfo back;
  readFrameExr(path, &back);
  EXPECT_EQ(back.idTable, info.idTable);
  EXPECT_EQ(back.inputManifest, info.inputManifest);
  Imf::InputFile file(path.c_str());
  for (auto a = file.header().begin(); a != file.header().end(); ++a) {
    const auto* text = dynamic_cast<const Imf::StringAttribute*>(&a.attribute());
    if (text) {
      EXPECT_LE(text->value().size(), 255u) << a.name();
    }
  }
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  EXPECT_EQ(std::system(("ffmpeg -nostdin -v error -i '" + path + "' -f null - >/dev/null 2>&1").c_str()), 0)
      << "ffmpeg cannot read " << path;
}

// The tools compositors use read the stored golden frame: OpenImageIO's oiiotool lists every
// channel with its type, exrheader the header (both from Debian: openimageio-tools, openexr).
TEST(ExrOutput, FramesOpenInOiiotoolAndExrheader) {
  const std::string frame = std::string(ATHLETICS_SOURCE_DIR) + "/tests/render/golden/tiny.0012.exr";
  if (std::system("command -v oiiotool >/dev/null 2>&1") != 0) GTEST_SKIP() << "oiiotool is not installed";
  const std::string listing = testing_support::renderTempDir("exr_tools") + "/oiiotool.txt";
  ASSERT_EQ(std::system(("oiiotool --info -v '" + frame + "' > '" + listing + "' 2>&1").c_str()), 0);
  std::ifstream in(listing);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* channel : {"R (half)", "G (half)", "B (half)", "A (half)", "Z (float)", "id (float)", "N.X (float)",
                              "N.Y (float)", "N.Z (float)", "P.X (float)", "P.Y (float)", "P.Z (float)"})
    EXPECT_NE(text.find(channel), std::string::npos) << channel << " missing from:\n" << text;
  EXPECT_NE(text.find("athletics/frame: 12"), std::string::npos) << text;
  if (std::system("command -v exrheader >/dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("exrheader '" + frame + "' >/dev/null 2>&1").c_str()), 0);
  }
}

TEST(ExrOutput, AnUnwritableTargetIsARunError) {
  FrameImage image;
  image.resize(2, 2);
  EXPECT_THROW(writeFrameExr("/nonexistent-dir/f.exr", image, FrameInfo{}), RunError);
}

}  // namespace
}  // namespace athletics::render
