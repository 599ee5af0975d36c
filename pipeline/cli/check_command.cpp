// athletics check SHOT.yaml [--root DIR]: validate a shot, write nothing.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "athletics/shot.hpp"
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

// A mistake on the command line: usage on stderr, exit code 2.
int badArguments(const std::string& what) {
  std::fprintf(stderr, "athletics check: %s\n\n%s", what.c_str(), kCheckUsage);
  return kExitBadInput;
}

std::string defaultRoot() {
  const char* fromEnvironment = std::getenv("ATHLETICS_ROOT");
  return fromEnvironment && *fromEnvironment ? fromEnvironment : ATHLETICS_SOURCE_DIR;
}

std::string plural(std::size_t count, const char* word) {
  return std::to_string(count) + " " + word + (count == 1 ? "" : "s");
}

}  // namespace

int runCheck(const std::vector<std::string>& args) {
  std::string shotPath;
  std::string root = defaultRoot();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kCheckUsage, stdout);
      return kExitOk;
    }
    if (arg == "--root") {
      if (i + 1 == args.size()) return badArguments("--root needs a directory");
      root = args[++i];
    } else if (arg.rfind("--root=", 0) == 0) {
      root = arg.substr(7);
    } else if (!arg.empty() && arg[0] == '-') {
      return badArguments("unknown option '" + arg + "'");
    } else if (shotPath.empty()) {
      shotPath = arg;
    } else {
      return badArguments("one shot at a time (got '" + shotPath + "' and '" + arg + "')");
    }
  }
  if (shotPath.empty()) return badArguments("no shot given");

  const Shot shot = loadShot(shotPath, root);  // InputError is reported by main()
  std::printf("%s: ok: shot '%s', %s, frames %d-%d at %g fps (%.1f s)\n", shotPath.c_str(), shot.name.c_str(),
              plural(shot.actors.size(), "actor").c_str(), shot.firstFrame, shot.lastFrame, shot.fps,
              shot.duration());
  return kExitOk;
}

}  // namespace athletics::cli
