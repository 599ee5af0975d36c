// The simulation stage: shot in, recording (for cache/SHOT/sim.h5) out. Simbody stays inside.
#pragma once

#include <functional>
#include <string>

#include "athletics/shot.hpp"
#include "athletics/sim_cache.hpp"

namespace athletics {

struct SimConfig {
  std::string projectRoot;   // where assets/ lives
  // Called now and then with the simulated time reached and the shot's duration, s.
  std::function<void(double simulatedTime, double duration)> progress;
  // If set, a run that fails (a fall, a numerical failure) leaves what it recorded up to the
  // failure here, so it can be written to a separate file and inspected.
  SimRecording* recordingOnFailure = nullptr;
  // simInputHash(shot, projectRoot) if the caller has already computed it (it reads every
  // model file), else empty and runSimulation computes it.
  std::string inputHash;
};

// Simulates the shot from t = 0 to shot.duration() and records it at shot.sim.sampleRate.
// Throws RunError naming the actor, the time and the controller state if an athlete falls
// (and the shot does not allow it) or the integration fails; InputError for bad assets.
SimRecording runSimulation(const Shot& shot, const SimConfig& config);

// The hash of exactly what the sim stage reads: the sim part of the shot, each actor's model
// files and behaviour data, and the cache format version.
std::string simInputHash(const Shot& shot, const std::string& projectRoot);

}  // namespace athletics
