// athletics render SHOT.yaml --sim cache/SHOT/sim.h5 -o renders/SHOT/: the render stage.
// Frames whose EXR already records the same input hash are skipped (and said so).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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
    "                        [--resolution WxH] [--samples N] [--quiet] [--root DIR]\n"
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
    "  --resolution WxH   override the shot's render.resolution (previews, tests), 1-8192 a side\n"
    "  --samples N        override the shot's render.samples, 1-4096; both overrides are part of\n"
    "                     each frame's input hash, so a preview frame never passes for a final one\n"
    "  --quiet            no progress output\n"
    "  --root DIR         project root holding assets/ (default: $ATHLETICS_ROOT, else the\n"
    "                     source tree this program was built from)\n"
    "  --help             print this and exit\n";

const char* kPreviewUsage =
    "usage: athletics preview SHOT.yaml -i DIR -o OUTDIR [--frames A-B] [--exposure EV] [--columns N]\n"
    "                         [--thumbnail W] [--no-mp4] [--quiet] [--root DIR]\n"
    "\n"
    "Makes previews of the rendered frames DIR/SHOT.####.exr: OUTDIR/SHOT.####.png (RGB tone\n"
    "mapped with the ACES filmic curve to 8-bit sRGB), OUTDIR/contact.png (a grid of thumbnails)\n"
    "and OUTDIR/SHOT.mp4 (ffmpeg, H.264, yuv420p, at the shot's fps). docs/render.md.\n"
    "\n"
    "options:\n"
    "  -i, --input DIR    the rendered frames (required), e.g. renders/stand/\n"
    "  -o, --output DIR   where to write the previews (required), e.g. renders/stand/preview/\n"
    "  --frames A-B       only frames A to B (the shot's own numbers); also --frames N\n"
    "  --exposure EV      scale the radiance by 2^EV before tone mapping (default 0)\n"
    "  --columns N        thumbnails per contact sheet row (default 8)\n"
    "  --thumbnail W      thumbnail width in px (default 160)\n"
    "  --no-mp4           PNGs and the contact sheet only, no ffmpeg\n"
    "  --quiet            no progress output\n"
    "  --root DIR         project root holding assets/ (default: $ATHLETICS_ROOT, else the source tree)\n"
    "  --help             print this and exit\n";

int badArguments(const std::string& what, const char* command = "render", const char* usage = kRenderUsage) {
  std::fprintf(stderr, "athletics %s: %s\n\n%s", command, what.c_str(), usage);
  return kExitBadInput;
}

bool parseInt(const std::string& text, int& value) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return false;
  value = std::stoi(text);
  return true;
}

bool parseResolution(const std::string& text, int& width, int& height) {
  const size_t x = text.find('x');
  return x != std::string::npos && parseInt(text.substr(0, x), width) && parseInt(text.substr(x + 1), height) &&
         width >= 1 && width <= 8192 && height >= 1 && height <= 8192;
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
        arg == "--threads" || arg == "--resolution" || arg == "--samples") {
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
      } else if (arg == "--resolution") {
        if (!parseResolution(value, config.width, config.height))
          return badArguments("--resolution takes WxH, each 1-8192 px (e.g. 320x180), not '" + value + "'");
      } else if (arg == "--samples") {
        if (!parseInt(value, config.samplesPerPixel) || config.samplesPerPixel < 1 || config.samplesPerPixel > 4096)
          return badArguments("--samples takes a whole number 1-4096, not '" + value + "'");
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

int runPreview(const std::vector<std::string>& args) {
  std::string shotPath, root = defaultProjectRoot();
  PreviewConfig config;
  bool quiet = false;
  const auto bad = [](const std::string& what) { return badArguments(what, "preview", kPreviewUsage); };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kPreviewUsage, stdout);
      return kExitOk;
    }
    if (arg == "-i" || arg == "--input" || arg == "-o" || arg == "--output" || arg == "--root" || arg == "--frames" ||
        arg == "--exposure" || arg == "--columns" || arg == "--thumbnail") {
      if (i + 1 == args.size()) return bad(arg + " needs a value");
      const std::string& value = args[++i];
      if (arg == "-i" || arg == "--input") config.framesDir = value;
      else if (arg == "-o" || arg == "--output") config.outputDir = value;
      else if (arg == "--root") root = value;
      else if (arg == "--frames") {
        if (!parseFrames(value, config.firstFrame, config.lastFrame))
          return bad("--frames takes A-B or N (whole frame numbers), not '" + value + "'");
      } else if (arg == "--exposure") {
        char* end = nullptr;
        config.exposureEv = std::strtod(value.c_str(), &end);
        if (value.empty() || *end || !std::isfinite(config.exposureEv) || std::fabs(config.exposureEv) > 20)
          return bad("--exposure takes a number of stops from -20 to 20, not '" + value + "'");
      } else if (arg == "--columns") {
        if (!parseInt(value, config.sheetColumns) || config.sheetColumns < 1 || config.sheetColumns > 100)
          return bad("--columns takes a whole number 1-100, not '" + value + "'");
      } else if (!parseInt(value, config.thumbnailWidth) || config.thumbnailWidth < 8 || config.thumbnailWidth > 1024) {
        return bad("--thumbnail takes a width of 8-1024 px, not '" + value + "'");
      }
    } else if (arg == "--no-mp4") {
      config.mp4 = false;
    } else if (arg == "--quiet") {
      quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return bad("unknown option '" + arg + "'");
    } else if (shotPath.empty()) {
      shotPath = arg;
    } else {
      return bad("one shot at a time (got '" + shotPath + "' and '" + arg + "')");
    }
  }
  if (shotPath.empty()) return bad("no shot given");
  if (config.framesDir.empty()) return bad("no frames folder given (-i renders/SHOT/)");
  if (config.outputDir.empty()) return bad("no output folder given (-o renders/SHOT/preview/)");
  const Shot shot = loadShot(shotPath, root);
  config.log = [&](const std::string& line) {
    if (!quiet) std::fprintf(stderr, "preview %s: %s\n", shot.name.c_str(), line.c_str());
  };
  athletics::runPreview(shot, config);
  return kExitOk;
}

}  // namespace athletics::cli
