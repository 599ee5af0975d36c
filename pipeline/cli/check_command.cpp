// athletics check SHOT.yaml [--root DIR]: validate a shot, write nothing.
#include <cstdio>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "athletics/shot.hpp"
#include "arguments.hpp"
#include "commands.hpp"

namespace athletics::cli {
namespace {

const char* kCheckUsage =
    "usage: athletics check SHOT.yaml [--root DIR]\n"
    "\n"
    "Reads and validates a shot (schema: shots/README.md) and prints a one-line summary.\n"
    "Every problem is reported as FILE:LINE:COL: key.path: message, with exit code 2.\n"
    "\n"
    "options:\n"
    "  --root DIR   project root holding assets/ (default: $ATHLETICS_ROOT, else the source tree\n"
    "               this program was built from)\n"
    "  --help       print this and exit\n";

std::string plural(std::size_t count, const char* word) {
  return std::to_string(count) + " " + word + (count == 1 ? "" : "s");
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
  return kExitOk;
}

}  // namespace athletics::cli
