// athletics check SHOT.yaml [--root DIR]: validate a shot, write nothing.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "athletics/path.hpp"
#include "athletics/shot.hpp"
#include "arguments.hpp"
#include "commands.hpp"

namespace athletics::cli {
namespace {

const char* kCheckUsage =
    "usage: athletics check SHOT.yaml [--root DIR]\n"
    "\n"
    "Reads and validates a shot (schema: shots/README.md) and prints a one-line summary, then\n"
    "one line per runner: how it starts, its path (length, corners, the tightest radius and the\n"
    "fastest speed the runner can hold on it) and how it stops.\n"
    "Every problem is reported as FILE:LINE:COL: key.path: message, with exit code 2.\n"
    "\n"
    "options:\n"
    "  --root DIR   project root holding assets/ (default: $ATHLETICS_ROOT, else the source tree\n"
    "               this program was built from)\n"
    "  --help       print this and exit\n";

std::string plural(std::size_t count, const char* word) {
  return std::to_string(count) + " " + word + (count == 1 ? "" : "s");
}

// "  bob: run from a stand; path 57.4 m, 2 corners, tightest radius 16 m (holds up to 4 m/s); stops at the end of
// the path"
std::string runSummary(const Actor& actor) {
  char text[256];
  std::string line = "  " + actor.name + ": run ";
  if (actor.startSpeed > 0) {
    std::snprintf(text, sizeof text, "at %g m/s", actor.startSpeed);
    line += text;
  } else {
    line += "from a stand";
  }
  if (actor.path) {
    const GroundPath path(actor.path->waypoints);
    std::size_t corners = 0;
    for (const GroundPath::Piece& piece : path.pieces()) corners += piece.curvature != 0;
    std::snprintf(text, sizeof text, "; path %.1f m, %s", path.length(), plural(corners, "corner").c_str());
    line += text;
    if (corners > 0) {
      // The corner's limit, or the runner's top speed on a path if that comes first.
      const double holds = std::min(kRunMaxPathSpeed, std::floor(100 * std::sqrt(kRunMaxLateralAcceleration * path.minimumRadius())) / 100);
      std::snprintf(text, sizeof text, ", tightest radius %g m (holds up to %g m/s)", path.minimumRadius(), holds);
      line += text;
    }
  } else {
    line += "; no path, heading from start.heading and heading keys";
  }
  if (actor.beyondLimits) line += "; beyond_limits: corners and changes of speed are not held to what the runner holds";
  const ChoreographyKey* stop = nullptr;
  for (const ChoreographyKey& key : actor.choreography) {
    if (key.numbers.count("stop")) stop = &key;
  }
  const bool stopsAtEnd = actor.path && actor.path->stopAtEnd;
  if (stop) {
    std::snprintf(text, sizeof text, "; stops at %g s%s", stop->time,
                  stopsAtEnd ? " or at the end of the path, whichever comes first" : "");
    line += text;
  } else {
    line += stopsAtEnd ? "; stops at the end of the path" : "; runs to the end of the shot";
  }
  return line;
}

}  // namespace

int runCheck(const std::vector<std::string>& args) {
  const CommandSpec spec{"check", kCheckUsage, {{"--root"}}, {}};
  const Arguments arguments(args, spec);
  if (arguments.help()) return kExitOk;
  const std::string& shotPath = arguments.shot();
  const std::string root = arguments.value("--root", defaultProjectRoot());

  const Shot shot = loadShot(shotPath, root);  // InputError is reported by main()
  std::printf("%s: ok: shot '%s', %s, frames %d-%d at %g fps (%.1f s)\n", shotPath.c_str(), shot.name.c_str(),
              plural(shot.actors.size(), "actor").c_str(), shot.firstFrame, shot.lastFrame, shot.fps,
              shot.duration());
  for (const Actor& actor : shot.actors) {
    if (actor.behaviour == "run") std::printf("%s\n", runSummary(actor).c_str());
  }
  return kExitOk;
}

}  // namespace athletics::cli
