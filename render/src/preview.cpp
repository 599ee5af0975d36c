// `athletics preview`: EXR frames to tone-mapped PNGs, a contact sheet and an MP4.
#include "preview.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "athletics/errors.hpp"
#include "athletics/render.hpp"
#include "stage_inputs.hpp"

extern char** environ;

namespace athletics::render {
namespace {

float srgbEncode(float v) { return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f; }

std::string pngPath(const std::string& dir, const std::string& shot, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, ".%04d.png", frame);
  return (std::filesystem::path(dir) / (shot + name)).string();
}

// Runs ffmpeg with these arguments (no shell); throws RunError unless it exits with 0.
void runFfmpeg(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>("ffmpeg"));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0)
    throw RunError("cannot run ffmpeg for the preview MP4: install it (apt-get install ffmpeg) or pass --no-mp4");
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw RunError("ffmpeg failed making the preview MP4 (its message is above)");
}

}  // namespace

uint8_t toneMap(float linear, float exposureScale) {
  const float x = std::max(0.0f, linear * exposureScale);
  if (!std::isfinite(x)) return 255;
  const float filmic = std::clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
  return uint8_t(std::lround(srgbEncode(filmic) * 255));
}

RgbImage toneMapFrame(const FrameImage& frame, double exposureEv) {
  const float scale = float(std::exp2(exposureEv));
  RgbImage image;
  image.width = frame.width;
  image.height = frame.height;
  const size_t n = size_t(frame.width) * size_t(frame.height);
  image.pixels.resize(3 * n);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) image.pixels[3 * i + c] = toneMap(frame.rgba[4 * i + c], scale);
  return image;
}

RgbImage contactSheet(const std::vector<RgbImage>& frames, int columns, int thumbnailWidth) {
  constexpr int kGap = 2;
  constexpr uint8_t kBackground = 40;
  RgbImage sheet;
  if (frames.empty()) return sheet;
  const RgbImage& first = frames.front();
  const int tw = thumbnailWidth;
  const int th = std::max(1, int(std::lround(double(tw) * first.height / first.width)));
  columns = std::clamp(columns, 1, int(frames.size()));
  const int rows = int((frames.size() + columns - 1) / columns);
  sheet.width = kGap + columns * (tw + kGap);
  sheet.height = kGap + rows * (th + kGap);
  sheet.pixels.assign(size_t(sheet.width) * sheet.height * 3, kBackground);
  for (size_t k = 0; k < frames.size(); ++k) {
    const RgbImage& f = frames[k];
    const int x0 = kGap + int(k % columns) * (tw + kGap), y0 = kGap + int(k / columns) * (th + kGap);
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        // The box of source pixels this thumbnail pixel covers (at least one).
        const int sx0 = x * f.width / tw, sx1 = std::max(sx0 + 1, (x + 1) * f.width / tw);
        const int sy0 = y * f.height / th, sy1 = std::max(sy0 + 1, (y + 1) * f.height / th);
        unsigned sum[3] = {0, 0, 0};
        for (int sy = sy0; sy < sy1; ++sy)
          for (int sx = sx0; sx < sx1; ++sx)
            for (int c = 0; c < 3; ++c) sum[c] += f.pixels[(size_t(sy) * f.width + sx) * 3 + c];
        const unsigned count = unsigned((sx1 - sx0) * (sy1 - sy0));
        uint8_t* out = &sheet.pixels[(size_t(y0 + y) * sheet.width + x0 + x) * 3];
        for (int c = 0; c < 3; ++c) out[c] = uint8_t((sum[c] + count / 2) / count);
      }
  }
  return sheet;
}

}  // namespace athletics::render

namespace athletics {

PreviewResult runPreview(const Shot& shot, const PreviewConfig& config) {
  using namespace render;
  const auto [first, last] = checkedFrameRange(shot, config.firstFrame, config.lastFrame);
  PreviewResult result;
  std::vector<RgbImage> frames;
  for (int frame = first; frame <= last; ++frame) {
    const std::string exr = framePath(config.framesDir, shot.name, frame);
    if (!std::filesystem::is_regular_file(exr))
      throw InputError(SourceLocation{exr, 0, 0}, "",
                       "frame " + std::to_string(frame) + " is not rendered: run `athletics render` (or make) first");
    frames.push_back(toneMapFrame(readFrameExr(exr), config.exposureEv));
    if (frames.back().width != frames.front().width || frames.back().height != frames.front().height)
      throw InputError(SourceLocation{exr, 0, 0}, "",
                       "frames of different sizes: re-render the shot with one resolution before previewing it");
    result.pngs.push_back(pngPath(config.outputDir, shot.name, frame));
    writePng(result.pngs.back(), frames.back());
  }
  result.contactSheet = (std::filesystem::path(config.outputDir) / "contact.png").string();
  writePng(result.contactSheet, contactSheet(frames, config.sheetColumns, config.thumbnailWidth));
  if (config.log) config.log(std::to_string(frames.size()) + " PNGs and " + result.contactSheet);
  if (!config.mp4) return result;

  result.mp4 = (std::filesystem::path(config.outputDir) / (shot.name + ".mp4")).string();
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.17g", shot.fps);
  writeFileAtomically(result.mp4, [&](const std::string& temporary) {
    // One encoder thread and bit-exact flags: the same PNGs give the same bytes. H.264 in
    // yuv420p wants even sides, hence the pad; no metadata (it would carry the encoder build).
    runFfmpeg({"-nostdin", "-y", "-loglevel", "error", "-framerate", fps, "-start_number", std::to_string(first), "-i",
               (std::filesystem::path(config.outputDir) / (shot.name + ".%04d.png")).string(), "-frames:v",
               std::to_string(last - first + 1), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset",
               "medium", "-crf", "18", "-pix_fmt", "yuv420p", "-threads", "1", "-map_metadata", "-1", "-fflags",
               "+bitexact", "-flags:v", "+bitexact", "-movflags", "+faststart", "-f", "mp4", temporary});
  });
  if (config.log) config.log("wrote " + result.mp4);
  return result;
}

}  // namespace athletics
