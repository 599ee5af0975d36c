// athletics: the command-line front end. It only parses arguments, calls a stage library and
// reports; errors are caught here and nowhere else.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "commands.hpp"

namespace {

const char* kUsage =
    "usage: athletics COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  check SHOT.yaml                      validate a shot, write nothing\n"
    "  sim SHOT.yaml -o cache/SHOT/sim.h5   run the simulation stage\n"
    "  inspect CACHE.h5 [...]               summarise, list, export or plot a cache\n"
    "  render SHOT.yaml --sim CACHE.h5 -o renders/SHOT/   ray trace the frames to OpenEXR\n"
    "  preview SHOT.yaml -i renders/SHOT/ -o renders/SHOT/preview/   PNGs, contact sheet, MP4\n"
    "\n"
    "Run `athletics COMMAND --help` for a command's options.\n"
    "Exit codes: 0 success, 1 failure while running, 2 bad input.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace athletics;
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return kExitBadInput;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "--help" || command == "-h" || command == "help") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (command == "--version") {
      std::printf("athletics %s\n", ATHLETICS_VERSION);
      return kExitOk;
    }
    if (command == "check") return cli::runCheck(args);
    if (command == "sim") return cli::runSim(args);
    if (command == "inspect") return cli::runInspect(args);
    if (command == "render") return cli::runRender(args);
    if (command == "preview") return cli::runPreview(args);
    std::fprintf(stderr, "athletics: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return kExitBadInput;
  } catch (const InputError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return kExitBadInput;
  } catch (const RunError& error) {
    std::fprintf(stderr, "athletics %s: error: %s\n", command.c_str(), error.what());
    return kExitFailure;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "athletics %s: internal error: %s\n", command.c_str(), error.what());
    return kExitFailure;
  }
}
