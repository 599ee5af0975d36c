// `athletics sim` as a stage: reuses a valid cache, rebuilds a corrupt or foreign one, never
// writes on bad input, and keeps a fall's partial recording out of the cache.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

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
const std::string kSource = ATHLETICS_SOURCE_DIR;

using test_files::CommandRun;
using test_files::readBytes;

CommandRun run(const std::string& arguments) { return test_files::runCommand(kBinary + " " + arguments); }

// A quarter-second stand shot (6 frames at 24 fps): enough to exercise the stage quickly.
std::string shortShot(const std::string& extraActorKeys = "", const std::string& disturbances = "") {
  return "shot: quick\n"
         "frames: [1, 6]\n"
         "fps: 24\n"
         "actors:\n"
         "  - name: woman\n"
         "    model: woman\n"
         "    behaviour: stand\n" +
         extraActorKeys + disturbances;
}

class SimCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kBinary)) GTEST_SKIP() << kBinary << " is not built yet";
    dir_ = test_files::freshTempDir("sim_command_test");
    shot_ = dir_ + "/quick.yaml";
    cache_ = dir_ + "/cache/quick/sim.h5";
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  void writeShot(const std::string& text) { std::ofstream(shot_) << text; }
  CommandRun sim(const std::string& extra = "") {
    return run("sim " + shot_ + " -o " + cache_ + " --quiet --root " + kSource + " " + extra);
  }

  std::string dir_, shot_, cache_;
};

TEST_F(SimCommand, SecondRunReusesTheCacheAndSaysSo) {
  writeShot(shortShot());
  ASSERT_EQ(sim().exitCode, 0);
  const std::string first = readBytes(cache_);
  const CommandRun again = run("sim " + shot_ + " -o " + cache_ + " --root " + kSource);
  EXPECT_EQ(again.exitCode, 0);
  EXPECT_NE(again.out.find("up to date"), std::string::npos) << again.out;
  EXPECT_EQ(readBytes(cache_), first);
}

// Not a terminal (popen): plain progress lines with simulated time, real-time factor and ETA.
TEST_F(SimCommand, ReportsProgressInPlainLinesWhenNotOnATerminal) {
  writeShot(shortShot());
  const CommandRun result = run("sim " + shot_ + " -o " + cache_ + " --root " + kSource);
  ASSERT_EQ(result.exitCode, 0) << result.out;
  EXPECT_NE(result.out.find("sim quick: "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("s simulated"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("x real time, ETA"), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find('\r'), std::string::npos) << "no bar redraws in a log";
  EXPECT_NE(result.out.find("wrote " + cache_), std::string::npos) << result.out;
}

TEST_F(SimCommand, CorruptCacheIsRebuiltNotUsed) {
  writeShot(shortShot());
  ASSERT_EQ(sim().exitCode, 0);
  const std::string good = readBytes(cache_);
  // Flip one byte in every 256 of the file's second half, where the chunked datasets are
  // (sim_cache_test corrupts one located chunk; here any damage must lead to a rebuild).
  std::string bad = good;
  for (std::size_t i = bad.size() / 2; i < bad.size(); i += 256) bad[i] = static_cast<char>(~bad[i]);
  std::ofstream(cache_, std::ios::binary) << bad;
  ASSERT_FALSE(verifySimCache(cache_));

  const CommandRun rebuilt = run("sim " + shot_ + " -o " + cache_ + " --root " + kSource);
  EXPECT_EQ(rebuilt.exitCode, 0) << rebuilt.out;
  EXPECT_EQ(rebuilt.out.find("up to date"), std::string::npos) << rebuilt.out;
  EXPECT_TRUE(verifySimCache(cache_));
  EXPECT_EQ(readBytes(cache_), good);  // deterministic: the rebuild gives the same bytes
}

TEST_F(SimCommand, CacheFromAnotherFormatVersionIsRebuilt) {
  writeShot(shortShot());
  ASSERT_EQ(sim().exitCode, 0);
  SimRecording old = readSimCache(cache_);
  old.formatVersion = kSimCacheFormatVersion + 1;
  writeSimCache(cache_, old);
  const CommandRun rebuilt = sim();
  EXPECT_EQ(rebuilt.exitCode, 0) << rebuilt.out;
  SimCacheHeader header;
  ASSERT_TRUE(readSimCacheHeader(cache_, header));
  EXPECT_EQ(header.formatVersion, kSimCacheFormatVersion);
}

TEST_F(SimCommand, BadShotExitsTwoAndWritesNothing) {
  writeShot(shortShot("    behavior: stand\n"));
  const CommandRun result = sim();
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.out.find("quick.yaml:8:5"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("did you mean"), std::string::npos) << result.out;
  EXPECT_FALSE(fs::exists(cache_));
  EXPECT_FALSE(fs::exists(fs::path(cache_).parent_path()));
}

TEST_F(SimCommand, FallFailsWithoutTouchingTheCacheAndKeepsTheFailedRun) {
  // A 900 N shove for 0.2 s at the torso knocks her over.
  writeShot(shortShot("", "disturbances:\n  - {actor: woman, body: torso, start: 0.05, duration: 0.2, force: [900, 0, 0]}\n")
                .replace(shortShot().find("frames: [1, 6]"), 14, "frames: [1, 48]"));
  const std::string failed = dir_ + "/sim.failed.h5";
  const CommandRun result = sim("--failed " + failed);
  EXPECT_EQ(result.exitCode, 1) << result.out;
  EXPECT_NE(result.out.find("actor 'woman'"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("fell"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("state '"), std::string::npos) << result.out;
  EXPECT_FALSE(fs::exists(cache_));
  ASSERT_TRUE(fs::exists(failed));
  const SimRecording partial = readSimCache(failed);
  ASSERT_FALSE(partial.time.empty());
  EXPECT_LT(partial.time.back(), 2.0);
}

}  // namespace
}  // namespace athletics
