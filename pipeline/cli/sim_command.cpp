// athletics sim SHOT.yaml -o cache/SHOT/sim.h5: the simulation stage. Does nothing (and says
// so) when the cache already holds a valid result for exactly these inputs.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "athletics/progress.hpp"
#include "athletics/shot.hpp"
#include "athletics/sim.hpp"
#include "athletics/sim_cache.hpp"
#include "commands.hpp"

namespace athletics::cli {
namespace {

const char* kSimUsage =
    "usage: athletics sim SHOT.yaml -o CACHE.h5 [--force] [--quiet] [--root DIR]\n"
    "\n"
    "Simulates the shot's athletes (Simbody) and writes the sim cache (docs/sim-cache.md).\n"
    "If CACHE.h5 already holds a valid result for the same inputs (the sim part of the shot,\n"
    "the models and behaviour data, the format version), nothing is simulated.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE  the cache to write (required), e.g. cache/stand/sim.h5\n"
    "  --force            simulate even if the cache is up to date\n"
    "  --quiet            no progress output\n"
    "  --failed FILE      if the run fails (a fall), write what was simulated up to the\n"
    "                     failure to FILE (never to the cache itself) for inspection\n"
    "  --root DIR         project root holding assets/ (default: $ATHLETICS_ROOT, else the\n"
    "                     source tree this program was built from)\n"
    "  --help             print this and exit\n";

int badArguments(const std::string& what) {
  std::fprintf(stderr, "athletics sim: %s\n\n%s", what.c_str(), kSimUsage);
  return kExitBadInput;
}

// A cache is reused only if it is ours, current, for these inputs and intact.
bool cacheIsCurrent(const std::string& path, const std::string& inputHash) {
  SimCacheHeader header;
  if (!readSimCacheHeader(path, header)) return false;
  return header.formatVersion == kSimCacheFormatVersion && header.inputHash == inputHash && verifySimCache(path);
}

}  // namespace

int runSim(const std::vector<std::string>& args) {
  std::string shotPath, output, failedOutput, root = defaultProjectRoot();
  bool force = false, quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kSimUsage, stdout);
      return kExitOk;
    }
    if (arg == "-o" || arg == "--output" || arg == "--root" || arg == "--failed") {
      if (i + 1 == args.size()) return badArguments(arg + " needs a value");
      (arg == "--root" ? root : arg == "--failed" ? failedOutput : output) = args[++i];
    } else if (arg == "--force") {
      force = true;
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
  if (output.empty()) return badArguments("no output given (-o cache/SHOT/sim.h5)");

  const Shot shot = loadShot(shotPath, root);
  const std::string inputHash = simInputHash(shot, root);
  if (!force && cacheIsCurrent(output, inputHash)) {
    // Touch it so make, which compares timestamps, sees the stage as done.
    std::filesystem::last_write_time(output, std::filesystem::file_time_type::clock::now());
    if (!quiet) std::fprintf(stderr, "sim %s: %s is up to date (inputs %.12s unchanged), nothing to do\n", shot.name.c_str(),
                             output.c_str(), inputHash.c_str());
    return kExitOk;
  }

  ProgressReporter progress("sim " + shot.name, quiet);
  SimConfig config;
  config.projectRoot = root;
  config.inputHash = inputHash;
  config.progress = [&](double done, double total) { progress.update(done, total); };
  SimRecording failedRecording;
  if (!failedOutput.empty()) config.recordingOnFailure = &failedRecording;
  SimRecording recording;
  try {
    recording = runSimulation(shot, config);
  } catch (const RunError&) {
    progress.finish("failed");
    if (!failedOutput.empty()) {
      writeSimCache(failedOutput, failedRecording);
      std::fprintf(stderr, "sim %s: wrote what was simulated before the failure to %s\n", shot.name.c_str(), failedOutput.c_str());
    }
    throw;
  }
  writeSimCache(output, recording);
  progress.finish("wrote " + output + " (" + std::to_string(recording.time.size()) + " samples at " +
                  std::to_string(static_cast<int>(recording.sampleRate)) + " Hz)");
  return kExitOk;
}

}  // namespace athletics::cli
