#include "stage_inputs.hpp"

#include <cstdio>

#include "athletics/errors.hpp"

namespace athletics::render {
namespace {

// %.17g round-trips every double, so two texts are equal exactly when the values are.
std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string vec(const Vec3& v) { return "[" + number(v[0]) + "," + number(v[1]) + "," + number(v[2]) + "]"; }

}  // namespace

std::string renderInputsCanonical(const Shot& shot) {
  std::string text = "shot " + shot.name + "\nfps " + number(shot.fps) + "\nfirst_frame " + std::to_string(shot.firstFrame) +
                     "\nlast_frame " + std::to_string(shot.lastFrame) + "\n";
  const Camera& c = shot.camera;
  text += "camera " + c.type + " fov " + number(c.fovDeg) + " aperture " + number(c.aperture) + " focus " +
          number(c.focusDistance);
  if (c.type == "look_at") text += " position " + vec(c.position) + " target " + vec(c.target);
  if (c.type == "tracking") text += " actor " + c.actor + " offset " + vec(c.offset) + " smoothing " + number(c.smoothing);
  if (c.type == "dolly") {
    text += " target " + vec(c.target) + " path";
    for (const Vec3& p : c.path) text += " " + vec(p);
  }
  text += "\n";
  for (const Light& l : shot.lights)
    text += "light " + l.type + " direction " + vec(l.direction) + " position " + vec(l.position) + " color " +
            vec(l.color) + " intensity " + number(l.intensity) + " angle " + number(l.angleDeg) + " size " +
            number(l.size) + "\n";
  const RenderSettings& r = shot.render;
  text += "render " + std::to_string(r.width) + "x" + std::to_string(r.height) + " samples " +
          std::to_string(r.samplesPerPixel) + " bounces " + std::to_string(r.maxBounces) + " shutter " +
          number(r.shutter) + "\n";
  for (const Prop& p : shot.environment.props)
    text += "prop " + p.name + " " + p.asset + " position " + vec(p.position) + " heading " + number(p.headingRad) +
            " scale " + vec(p.scale) + "\n";
  return text;
}

FrameRange checkedFrameRange(const Shot& shot, int first, int last) {
  const FrameRange range{first >= 0 ? first : shot.firstFrame, last >= 0 ? last : shot.lastFrame};
  if (range.first < shot.firstFrame || range.last > shot.lastFrame || range.first > range.last)
    throw InputError(SourceLocation{shot.file, 0, 0}, "frames",
                     "frames " + std::to_string(range.first) + "-" + std::to_string(range.last) +
                         " are not within the shot's frames " + std::to_string(shot.firstFrame) + "-" +
                         std::to_string(shot.lastFrame));
  return range;
}

}  // namespace athletics::render
