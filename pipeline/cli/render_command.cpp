// athletics render SHOT.yaml --sim cache/SHOT/sim.h5 -o renders/SHOT/: the render stage.
// Frames whose EXR already records the same input hash are skipped (and said so).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "athletics/render.hpp"
#include "athletics/shot.hpp"
#include "commands.hpp"

namespace athletics::cli {
namespace {

const char* kRenderUsage =
    "usage: athletics render SHOT.yaml --sim CACHE.h5 -o DIR [--frames A-B] [--force] [--threads N]\n"
    "                        [--quiet] [--root DIR]\n"
    "\n"
    "Ray traces the shot's frames (Embree) from the sim cache into DIR/SHOT.####.exr\n"
    "(multi-channel OpenEXR: RGBA, Z, N, P, id; docs/render.md). A frame whose EXR already\n"
    "records the same inputs (camera, lights, render settings, the cache's input hash, the\n"
    "meshes and materials, the frame's time, the renderer version) is not rendered again.\n"
    "\n"
    "options:\n"
    "  --sim FILE         the sim cache to read (required), e.g. cache/stand/sim.h5\n"
    "  -o, --output DIR   where to write the frames (required), e.g. renders/stand/\n"
    "  --frames A-B       render only frames A to B (the shot's own numbers); also --frames N\n"
    "  --force            render even the frames that are up to date\n"
    "  --threads N        threads to use (default: all cores)\n"
    "  --quiet            no progress output\n"
    "  --root DIR         project root holding assets/ (default: $ATHLETICS_ROOT, else the\n"
    "                     source tree this program was built from)\n"
    "  --help             print this and exit\n";

int badArguments(const std::string& what) {
  std::fprintf(stderr, "athletics render: %s\n\n%s", what.c_str(), kRenderUsage);
  return kExitBadInput;
}

bool parseInt(const std::string& text, int& value) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return false;
  value = std::stoi(text);
  return true;
}

bool parseFrames(const std::string& text, int& first, int& last) {
  const size_t dash = text.find('-');
  if (dash == std::string::npos) return parseInt(text, first) && parseInt(text, last);
  return parseInt(text.substr(0, dash), first) && parseInt(text.substr(dash + 1), last) && first <= last;
}

}  // namespace

int runRender(const std::vector<std::string>& args) {
  std::string shotPath, root = defaultProjectRoot();
  RenderConfig config;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kRenderUsage, stdout);
      return kExitOk;
    }
    if (arg == "-o" || arg == "--output" || arg == "--root" || arg == "--sim" || arg == "--frames" ||
        arg == "--threads") {
      if (i + 1 == args.size()) return badArguments(arg + " needs a value");
      const std::string& value = args[++i];
      if (arg == "--root") root = value;
      else if (arg == "--sim") config.simCachePath = value;
      else if (arg == "--frames") {
        if (!parseFrames(value, config.firstFrame, config.lastFrame))
          return badArguments("--frames takes A-B or N (whole frame numbers), not '" + value + "'");
      } else if (arg == "--threads") {
        if (!parseInt(value, config.threads) || config.threads < 1 || config.threads > 1024)
          return badArguments("--threads takes a whole number 1-1024, not '" + value + "'");
      } else config.outputDir = value;
    } else if (arg == "--force") {
      config.force = true;
    } else if (arg == "--quiet") {
      quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return badArguments("unknown option '" + arg + "'");
    } else if (shotPath.empty()) {
      shotPath = arg;
    } else {
      return badArguments("one shot at a time (got '" + shotPath + "' and '" + arg + "')");
    }
  }
  if (shotPath.empty()) return badArguments("no shot given");
  if (config.simCachePath.empty()) return badArguments("no sim cache given (--sim cache/SHOT/sim.h5)");
  if (config.outputDir.empty()) return badArguments("no output folder given (-o renders/SHOT/)");

  const Shot shot = loadShot(shotPath, root);
  config.projectRoot = root;
  // One line per frame (frames take seconds, so a line each is not noise): count, ETA.
  const auto start = std::chrono::steady_clock::now();
  config.progress = [&](int done, int total) {
    if (quiet) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const long eta = std::lround(wall / done * (total - done));
    std::fprintf(stderr, "render %s: %d/%d frames (%3.0f%%), %.1f s elapsed, ETA %ld:%02ld\n", shot.name.c_str(), done,
                 total, 100.0 * done / total, wall, eta / 60, eta % 60);
  };
  config.log = [&](const std::string& line) {
    if (!quiet) std::fprintf(stderr, "render %s: %s\n", shot.name.c_str(), line.c_str());
  };
  const RenderResult result = athletics::runRender(shot, config);
  char summary[256];
  std::snprintf(summary, sizeof summary, "%zu frames rendered, %zu up to date, in %s (%.2f Mrays/s)", result.written.size(),
                result.skipped.size(), config.outputDir.c_str(),
                result.seconds > 0 ? result.raysTraced / result.seconds / 1e6 : 0.0);
  if (!quiet) std::fprintf(stderr, "render %s: %s\n", shot.name.c_str(), summary);
  return kExitOk;
}

}  // namespace athletics::cli
