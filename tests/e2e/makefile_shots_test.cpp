// End to end: Makefile.shots drives the sim and render stages (and previews), and make and each
// stage's input hash together decide what is re-done (docs/caching.md). Renders are tiny (two
// frames, 32x18 px, 1 sample: RENDER_FLAGS) so the test stays cheap. Each test lays out a shots folder and a cache folder
// in a temporary directory and runs the real Makefile.shots on them with the athletics of this
// build (NO_BUILD=1: a make inside ctest inside `make test` must not start a second build).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct RunResult {
  int status = -1;     // make's exit status
  std::string output;  // stdout and stderr together
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the test shot";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Runs a shell command; its stdout (and whatever it redirects there) and exit status.
RunResult run(const std::string& command) {
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t got;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, got);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class MakefileShots : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    project_ = fs::temp_directory_path() /
               ("athletics_makefile_shots_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(project_);
    fs::create_directories(project_ / "shots");
    ASSERT_TRUE(fs::exists(fs::path(ATHLETICS_BINARY_DIR) / "bin" / "athletics"))
        << "athletics is not built in " << ATHLETICS_BINARY_DIR;
  }

  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(project_, ignored);
  }

  fs::path shotPath(const std::string& name) const { return project_ / "shots" / (name + ".yaml"); }
  fs::path cachePath(const std::string& name) const { return project_ / "cache" / name / "sim.h5"; }
  fs::path framePath(const std::string& name, int frame) const {
    char file[64];
    std::snprintf(file, sizeof file, "%s.%04d.exr", name.c_str(), frame);
    return project_ / "renders" / name / file;
  }

  // Writes a shot file whose timestamp is later than its cache's, as an editor saving it would.
  void writeShot(const std::string& name, const std::string& text) {
    writeFile(shotPath(name), text);
    std::error_code error;
    const fs::file_time_type cacheTime = fs::last_write_time(cachePath(name), error);
    if (!error && fs::last_write_time(shotPath(name)) <= cacheTime)
      fs::last_write_time(shotPath(name), cacheTime + std::chrono::milliseconds(10));
  }

  // The project's Makefile.shots on the temporary shots and cache folders. MAKEFLAGS and friends
  // of a make that may be running ctest are dropped: this is a make of its own.
  RunResult make(const std::string& extra = "") const {
    const std::string command = "cd '" + project_.string() +
                                "' && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u ATHLETICS_ROOT make -f '" +
                                ATHLETICS_SOURCE_DIR + "/Makefile.shots' NO_BUILD=1 SHOTS_DIR='" +
                                (project_ / "shots").string() + "' CACHE_DIR='" + (project_ / "cache").string() +
                                "' RENDER_DIR='" + (project_ / "renders").string() + "' BUILD_DIR='" + ATHLETICS_BINARY_DIR +
                                "' FRAMES=1-2 RENDER_FLAGS='--resolution 32x18 --samples 1' " + extra + " </dev/null 2>&1";
    return run(command);
  }

  fs::path project_;
};

const std::string kShortShot = readFile(fs::path(ATHLETICS_SOURCE_DIR) / "tests/e2e/data/short_stand.yaml");

TEST_F(MakefileShots, SimulatesOnceAndReSimulatesOnlyForInputsTheSimReads) {
  ASSERT_FALSE(kShortShot.empty()) << "tests/e2e/data/short_stand.yaml is missing";
  writeShot("short_stand", kShortShot);

  // First run: the cache appears; nothing to inspect is left behind.
  RunResult first = make();
  ASSERT_EQ(first.status, 0) << first.output;
  ASSERT_TRUE(fs::exists(cachePath("short_stand"))) << first.output;
  EXPECT_FALSE(fs::exists(project_ / "cache/short_stand/sim.failed.h5"));
  const std::string simulated = readFile(cachePath("short_stand"));
  EXPECT_NE(first.output.find("wrote"), std::string::npos) << first.output;
  // The render stage ran after the sim: the two frames asked for, and no others.
  ASSERT_TRUE(fs::exists(framePath("short_stand", 1))) << first.output;
  ASSERT_TRUE(fs::exists(framePath("short_stand", 2))) << first.output;
  EXPECT_FALSE(fs::exists(framePath("short_stand", 3))) << first.output;
  EXPECT_NE(first.output.find("2 frames rendered"), std::string::npos) << first.output;
  const std::string frame1 = readFile(framePath("short_stand", 1));

  // Nothing changed: make itself has nothing to do, the file is untouched.
  const fs::file_time_type firstTime = fs::last_write_time(cachePath("short_stand"));
  RunResult second = make();
  ASSERT_EQ(second.status, 0) << second.output;
  EXPECT_NE(second.output.find("Nothing to be done"), std::string::npos) << second.output;
  EXPECT_EQ(second.output.find("athletics sim"), std::string::npos) << second.output;
  EXPECT_EQ(second.output.find("athletics render"), std::string::npos) << second.output;
  EXPECT_EQ(fs::last_write_time(cachePath("short_stand")), firstTime);
  EXPECT_EQ(readFile(cachePath("short_stand")), simulated);

  // Only the camera changed: the rule runs, the stage finds the same input hash, simulates
  // nothing and leaves the same bytes; it touches the cache so make is satisfied next time.
  writeShot("short_stand", replaced(kShortShot, "fov: 35", "fov: 50"));
  RunResult camera = make();
  ASSERT_EQ(camera.status, 0) << camera.output;
  EXPECT_NE(camera.output.find("athletics sim"), std::string::npos) << camera.output;
  EXPECT_NE(camera.output.find("up to date"), std::string::npos) << camera.output;
  EXPECT_NE(camera.output.find("nothing to do"), std::string::npos) << camera.output;
  EXPECT_EQ(camera.output.find("wrote"), std::string::npos) << camera.output;
  EXPECT_EQ(readFile(cachePath("short_stand")), simulated);
  // ... and the render stage re-renders both frames, which now differ.
  EXPECT_NE(camera.output.find("2 frames rendered, 0 up to date"), std::string::npos) << camera.output;
  EXPECT_NE(readFile(framePath("short_stand", 1)), frame1);
  RunResult afterCamera = make();
  ASSERT_EQ(afterCamera.status, 0) << afterCamera.output;
  EXPECT_NE(afterCamera.output.find("Nothing to be done"), std::string::npos) << afterCamera.output;

  // The choreography changed: re-simulated, and the cache is a different file.
  writeShot("short_stand", replaced(kShortShot, "- {time: 0.0, pose: neutral, ramp: 0}",
                                    "- {time: 0.0, pose: neutral, ramp: 0}\n"
                                    "      - {time: 0.1, pose: arms_raised, ramp: 0.1}"));
  RunResult choreography = make();
  ASSERT_EQ(choreography.status, 0) << choreography.output;
  EXPECT_NE(choreography.output.find("wrote"), std::string::npos) << choreography.output;
  EXPECT_NE(readFile(cachePath("short_stand")), simulated);
  EXPECT_NE(choreography.output.find("2 frames rendered"), std::string::npos) << choreography.output;
}

// `make preview`: PNGs, a contact sheet and (with ffmpeg) an MP4; and the EXR frames open in
// ffmpeg, whose EXR reader once choked on our long header attributes.
TEST_F(MakefileShots, PreviewMakesPngsAContactSheetAndAnMp4) {
  ASSERT_FALSE(kShortShot.empty()) << "tests/e2e/data/short_stand.yaml is missing";
  writeShot("short_stand", kShortShot);
  const bool ffmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
  RunResult result = make(std::string("short_stand-preview") + (ffmpeg ? "" : " PREVIEW_FLAGS=--no-mp4"));
  ASSERT_EQ(result.status, 0) << result.output;
  const fs::path preview = project_ / "renders/short_stand/preview";
  EXPECT_TRUE(fs::exists(preview / "short_stand.0001.png")) << result.output;
  EXPECT_TRUE(fs::exists(preview / "short_stand.0002.png")) << result.output;
  EXPECT_FALSE(fs::exists(preview / "short_stand.0003.png")) << result.output;
  EXPECT_TRUE(fs::exists(preview / "contact.png")) << result.output;
  RunResult again = make("short_stand-preview");
  EXPECT_NE(again.output.find("Nothing to be done"), std::string::npos) << again.output;
  if (!ffmpeg) GTEST_SKIP() << "ffmpeg is not installed: no MP4, and the EXR frames are not tried in ffmpeg";
  ASSERT_TRUE(fs::exists(preview / "short_stand.mp4")) << result.output;
  EXPECT_GT(fs::file_size(preview / "short_stand.mp4"), 100u);
  const RunResult decode =
      run("ffmpeg -nostdin -v error -i '" + framePath("short_stand", 1).string() + "' -f null - 2>&1");
  EXPECT_EQ(decode.status, 0) << decode.output;
  EXPECT_EQ(decode.output, "") << "ffmpeg reading " << framePath("short_stand", 1);
}

TEST_F(MakefileShots, BadShotFailsWithItsLocationAndLeavesNoCache) {
  ASSERT_FALSE(kShortShot.empty()) << "tests/e2e/data/short_stand.yaml is missing";
  writeShot("bad", replaced(replaced(kShortShot, "shot: short_stand", "shot: bad"), "    behaviour: stand\n",
                            "    behavior: stand\n"));
  RunResult result = make();
  EXPECT_NE(result.status, 0) << result.output;
  EXPECT_TRUE(std::regex_search(result.output, std::regex("bad\\.yaml:[0-9]+:[0-9]+: ")))
      << "no FILE:LINE:COL in:\n" << result.output;
  EXPECT_NE(result.output.find("behaviour"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(cachePath("bad")));
  EXPECT_FALSE(fs::exists(project_ / "cache/bad/sim.failed.h5"));
}

TEST_F(MakefileShots, ShotsRunInParallelEachIntoItsOwnCache) {
  ASSERT_FALSE(kShortShot.empty()) << "tests/e2e/data/short_stand.yaml is missing";
  writeShot("one", replaced(kShortShot, "shot: short_stand", "shot: one"));
  writeShot("two", replaced(replaced(kShortShot, "shot: short_stand", "shot: two"), "position: [0, 0]",
                            "position: [1, 2]"));
  RunResult result = make("-j2");
  ASSERT_EQ(result.status, 0) << result.output;
  ASSERT_TRUE(fs::exists(cachePath("one"))) << result.output;
  ASSERT_TRUE(fs::exists(cachePath("two"))) << result.output;
  EXPECT_NE(readFile(cachePath("one")), readFile(cachePath("two")));
  // Only the products are left: no temporary files beside them.
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(project_ / "cache")) {
    if (entry.is_regular_file()) {
      EXPECT_EQ(entry.path().filename(), "sim.h5") << entry.path();
    }
  }
}

}  // namespace
