// Benchmark of the simulation stage (not a test): the real-time factor of the stand shot
// through the whole stage (controller, contact bookkeeping, fall checks, recording), beside
// the same Simbody system stepped bare — same integrator and accuracy, the servos holding the
// start pose, no controller updates, no checks, no recording. One thread (Simbody is serial).
//
//   build/bin/bench_sim_stand [SHOT.yaml] [--repeat N]
//
// Figures go to BENCHMARKS.md with the command and the machine.
#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "athletics/shot.hpp"
#include "athletics/sim.hpp"
#include "model/human_system.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// Holds every DOF at the commands its real controller gave at t = 0: the servo force stays
// (the model needs joint torques to keep its shape) but nothing is computed per step.
class HoldStartPose : public athletics::sim::ActorController {
 public:
  explicit HoldStartPose(std::vector<athletics::sim::ServoCommand> commands)
      : ActorController({"hold"}), commands_(std::move(commands)) {}
  void command(const SimTK::State&, std::vector<athletics::sim::ServoCommand>& commands) const override {
    commands = commands_;
  }
  void update(const SimTK::State&) override {}

 private:
  std::vector<athletics::sim::ServoCommand> commands_;
};

// Steps the shot's system with the pipeline's integrator settings and no controller.
double bareSimbodySeconds(const athletics::Shot& shot, const std::string& root, double& simulated, double& loadSeconds) {
  const Clock::time_point loadBegin = Clock::now();
  athletics::sim::ShotSystem system(shot, root);
  loadSeconds = seconds(loadBegin);
  SimTK::State state = system.makeInitialState();
  system.system().realize(state, SimTK::Stage::Velocity);
  for (athletics::sim::ActorModel& actor : system.actors()) {
    std::vector<athletics::sim::ServoCommand> start;
    actor.controller->command(state, start);
    actor.controller = std::make_unique<HoldStartPose>(start);
  }
  const Clock::time_point begin = Clock::now();
  SimTK::CPodesIntegrator integrator(system.system(), SimTK::CPodes::BDF, SimTK::CPodes::Newton);
  integrator.setAccuracy(shot.sim.accuracy);
  integrator.setOrderLimit(2);  // as the stage does (sim/src/simulation.cpp)
  integrator.initialize(state);
  const double step = 1.0 / shot.sim.sampleRate;
  const long samples = static_cast<long>(shot.duration() * shot.sim.sampleRate + 1e-9);
  for (long i = 1; i <= samples; ++i)
    while (integrator.getTime() < i * step - 1e-12 && !integrator.isSimulationOver()) integrator.stepTo(i * step);
  simulated = integrator.getTime();
  const double wall = seconds(begin);
  std::printf("  (bare run: %d steps, %d force evaluations)\n", integrator.getNumStepsTaken(), integrator.getNumRealizations());
  return wall;
}

}  // namespace

int main(int argc, char** argv) {
  std::string shotPath = std::string(ATHLETICS_SOURCE_DIR) + "/shots/stand.yaml";
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else shotPath = arg;
  }
  const std::string root = ATHLETICS_SOURCE_DIR;
  const athletics::Shot shot = athletics::loadShot(shotPath, root);

  double bestStage = 1e30, bestBare = 1e30, bestLoad = 1e30, bareSimulated = 0;
  for (int r = 0; r < repeat; ++r) {
    athletics::SimConfig config;
    config.projectRoot = root;
    const Clock::time_point begin = Clock::now();
    const athletics::SimRecording recording = athletics::runSimulation(shot, config);
    bestStage = std::min(bestStage, seconds(begin));
    double load = 0;
    bestBare = std::min(bestBare, bareSimbodySeconds(shot, root, bareSimulated, load));
    bestLoad = std::min(bestLoad, load);
  }
  const double duration = shot.duration();
  std::printf("shot %s: %.2f s simulated, best of %d runs\n", shot.name.c_str(), duration, repeat);
  std::printf("  sim stage (runSimulation, incl. model load): %7.3f s wall  %6.2fx real time\n", bestStage,
              duration / bestStage);
  std::printf("  bare Simbody (same system and integrator):   %7.3f s wall  %6.2fx real time (%.2f s reached)\n", bestBare,
              bareSimulated / bestBare, bareSimulated);
  std::printf("  of which building the system (meshes, mass properties): %.3f s; stage without it: %.2fx real time\n",
              bestLoad, duration / (bestStage - bestLoad));
  std::printf("  pipeline overhead: %.2fx the bare Simbody cost (target <= 1.3); without the model load %.2fx\n",
              bestStage / bestBare, (bestStage - bestLoad) / bestBare);
  return 0;
}
