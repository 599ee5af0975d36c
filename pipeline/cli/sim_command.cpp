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
#include "arguments.hpp"
#include "commands.hpp"

namespace athletics::cli {
namespace {

const char* kSimUsage =
    "usage: athletics sim SHOT.yaml -o CACHE.h5 [--force] [--quiet] [--failed FILE] [--root DIR]\n"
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

// A cache is reused only if it is ours, current, for these inputs and intact.
bool cacheIsCurrent(const std::string& path, const std::string& inputHash) {
  SimCacheHeader header;
  if (!readSimCacheHeader(path, header)) return false;
  return header.formatVersion == kSimCacheFormatVersion && header.inputHash == inputHash && verifySimCache(path);
}

}  // namespace

int runSim(const std::vector<std::string>& args) {
  const CommandSpec spec{"sim", kSimUsage, {{"-o", "--output"}, {"--root"}, {"--failed"}}, {"--force", "--quiet"}};
  const Arguments arguments(args, spec);
  if (arguments.help()) return kExitOk;
  const std::string& shotPath = arguments.shot();
  const std::string output = arguments.required("-o", "-o cache/SHOT/sim.h5");
  const std::string failedOutput = arguments.value("--failed");
  const std::string root = arguments.value("--root", defaultProjectRoot());
  const bool force = arguments.has("--force"), quiet = arguments.has("--quiet");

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
