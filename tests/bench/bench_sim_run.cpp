// Benchmark of the simulation stage on running (not a test; issue 4 §4): the real-time factor
// (simulated s / wall s) of a straight run of the man, with the integrator's work and the
// physics audit (support/physics_audit.hpp, the same check as tests/sim/simulation_test.cpp).
// One core: the stage is serial; the program pins itself to one CPU so a second core running
// someone else's job does not lend it time.
//
//   build/bin/bench_sim_run [--seconds 20] [--speed 4] [--cpu 0] [--upright-only] [--newton C]
//
// Two runs of the same shot, because the runner may fall (docs/running.md):
//  1. allow_fall: false — the stage stops at the fall as it would in production; this gives
//     the time to the fall and the real-time factor while the runner is up;
//  2. allow_fall: true — the whole request (20 s), the fallen body included; the real-time
//     factor over it is not a running figure once the runner is down, so both are printed.
// --upright-only skips run 2 (integrator experiments: did it fall, how fast, how much work).
// --newton C sets the shot's sim.newton_convergence (default: the shot's default).
// Each run prints a digest of its recording: a speed-up that keeps the physics and the control
// laws keeps the digest (and the integrator's counts) unchanged, to the bit.
// Figures go to BENCHMARKS.md ("Sim: running") with the command and the machine.
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../sim/run_test_shot.hpp"
#include "../support/physics_audit.hpp"
#include "athletics/errors.hpp"
#include "athletics/shot.hpp"
#include "athletics/sim.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// The stage's minimum control rate (sim/src/simulation.cpp, kMinControlRate): a control tick
// falls on every multiple of sample_rate * ceil(240 / sample_rate).
constexpr double kStageMinControlRate = 240;  // Hz

// The straight-run shot of the run tests (the man without a configuration is the runner:
// 17 segments, 30 DOF), so the benchmark measures what the tests run.
athletics::Shot runShot(double seconds, double speed, bool allowFall) {
  return athletics::run_testing::straightRunShot(allowFall ? "bench_run_fall" : "bench_run", speed, seconds, allowFall);
}

struct Run {
  athletics::SimRecording recording;
  double wall = 0;                 // s, the whole runSimulation call (model load included)
  double reached = 0;              // s simulated (the shot's duration, or the fall)
  std::string failure;             // the stage's message if it stopped
  std::string inputError;          // the stage's message if it rejected its input (run.yaml, the shot)
  std::string integratorStats;     // the stage's ATHLETICS_SIM_STATS line (runs that finish)
  std::vector<std::pair<double, double>> progress;  // (simulated s, wall s) per sample
};

// The stage prints its integrator counts to stderr when ATHLETICS_SIM_STATS is set; they are
// captured from a temporary file so the report can quote them.
Run simulate(const athletics::Shot& shot, const std::string& dir) {
  Run run;
  athletics::SimConfig config;
  config.projectRoot = ATHLETICS_SOURCE_DIR;
  config.recordingOnFailure = &run.recording;
  const Clock::time_point begin = Clock::now();
  config.progress = [&](double simulated, double) { run.progress.emplace_back(simulated, secondsSince(begin)); };
  const std::string statsPath = dir + "/stats.txt";
  std::fflush(stderr);
  const int savedStderr = dup(2);
  if (std::FILE* capture = std::fopen(statsPath.c_str(), "w")) {
    dup2(fileno(capture), 2);
    std::fclose(capture);
  }
  try {
    run.recording = athletics::runSimulation(shot, config);
  } catch (const athletics::RunError& error) {
    run.failure = error.what();
  } catch (const athletics::InputError& error) {
    // Caught here, not in main: stderr is still the statistics file, and the message must
    // reach the terminal once it is restored.
    run.inputError = error.what();
  }
  run.wall = secondsSince(begin);
  std::fflush(stderr);
  dup2(savedStderr, 2);
  close(savedStderr);
  std::ifstream in(statsPath);
  run.integratorStats.assign(std::istreambuf_iterator<char>(in), {});
  while (!run.integratorStats.empty() && run.integratorStats.back() == '\n') run.integratorStats.pop_back();
  run.reached = run.recording.time.empty() ? 0 : run.recording.time.back();
  return run;
}

// FNV-1a over the recorded motion (times, body poses, joint angles and torques, contact forces).
std::uint64_t recordingDigest(const athletics::SimRecording& recording) {
  std::uint64_t hash = 1469598103934665603ull;
  const auto add = [&](const std::vector<double>& values) {
    for (double v : values) {
      unsigned char bytes[sizeof v];
      std::memcpy(bytes, &v, sizeof v);
      for (unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ull;
    }
  };
  add(recording.time);
  for (const athletics::ActorTrack& actor : recording.actors) {
    for (const athletics::BodyTrack& body : actor.bodies) { add(body.position); add(body.orientation); }
    for (const athletics::JointTrack& joint : actor.joints) { add(joint.angle); add(joint.torque); }
    for (const athletics::ContactTrack& contact : actor.contacts) add(contact.force);
  }
  return hash;
}

// Wall time at which the run reached simulated time t (from the progress calls).
double wallAt(const Run& run, double t) {
  for (const auto& [simulated, wall] : run.progress)
    if (simulated >= t - 1e-9) return wall;
  return run.wall;
}

bool reportAudit(const char* what, const athletics::SimRecording& recording) {
  if (recording.actors.empty() || recording.time.empty()) {
    std::printf("  physics audit (%s): no samples\n", what);
    return false;
  }
  const athletics::physics_audit::NewtonAudit audit = athletics::physics_audit::auditNewton(recording, recording.actors[0]);
  const bool holds = audit.worst < 0.01 * audit.weight;  // the tests' tolerance (simulation_test.cpp)
  std::printf("  physics audit (%s, %zu samples): worst |m a - F_contact - F_dist - m g| = %.3g N = %.3g %% of m g "
              "(%.1f N) at t = %.3f s: %s\n",
              what, audit.samples, audit.worst, 100 * audit.worst / audit.weight, audit.weight, audit.worstTime,
              holds ? "holds (< 1 %)" : "FAILS (>= 1 %)");
  return holds;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 20, speed = 4;
  int cpu = 0;
  bool uprightOnly = false;
  double newton = athletics::SimSettings{}.newtonConvergence;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (arg == "--speed" && i + 1 < argc) speed = std::atof(argv[++i]);
    else if (arg == "--cpu" && i + 1 < argc) cpu = std::atoi(argv[++i]);
    else if (arg == "--upright-only") uprightOnly = true;
    else if (arg == "--newton" && i + 1 < argc) newton = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_sim_run [--seconds S] [--speed V] [--cpu N (-1: do not pin)] [--upright-only] [--newton C]\n");
      return 2;
    }
  }
  if (cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0) std::perror("sched_setaffinity");
    else std::printf("pinned to CPU %d\n", cpu);
  }
  const std::string dir = (std::filesystem::temp_directory_path() / ("bench_sim_run_" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  setenv("ATHLETICS_SIM_STATS", "1", 1);

  std::printf("run at %.2f m/s, %.1f s requested, the man (runner)\n", speed, seconds);
  const auto shotFor = [&](bool allowFall) {
    athletics::Shot shot = runShot(seconds, speed, allowFall);
    shot.sim.newtonConvergence = newton;
    return shot;
  };
  std::printf("integrator: Newton convergence coefficient %g\n", newton);
  const Run upright = simulate(shotFor(false), dir);
  const Run whole = uprightOnly || !upright.inputError.empty() ? Run{} : simulate(shotFor(true), dir);
  std::filesystem::remove_all(dir);
  if (!upright.inputError.empty()) {
    std::fprintf(stderr, "bench_sim_run: %s\n", upright.inputError.c_str());
    return 2;
  }

  bool audits = true;
  std::printf("1. allow_fall: false (the stage stops at a fall)\n");
  if (upright.failure.empty()) {
    std::printf("  no fall: %.2f s simulated in %.3f s wall: %.2fx real time\n", upright.reached, upright.wall,
                upright.reached / upright.wall);
  } else {
    std::printf("  stopped: %s\n", upright.failure.c_str());
    std::printf("  ran %.3f s before the fall, in %.3f s wall: %.2fx real time while upright\n", upright.reached,
                upright.wall, upright.reached / upright.wall);
  }
  if (!upright.integratorStats.empty()) std::printf("  %s\n", upright.integratorStats.c_str());
  std::printf("  recording digest %016llx\n", static_cast<unsigned long long>(recordingDigest(upright.recording)));
  audits = reportAudit("until the stop", upright.recording) && audits;
  if (uprightOnly) return audits ? 0 : 1;

  std::printf("2. allow_fall: true (the whole request)\n");
  if (!whole.failure.empty()) std::printf("  stopped: %s\n", whole.failure.c_str());
  const size_t samples = whole.recording.time.size();
  const double sampleRate = whole.recording.sampleRate;
  const long ticks = samples > 1 ? long(samples - 1) * long(std::ceil(kStageMinControlRate / sampleRate)) : 0;
  std::printf("  %.2f s simulated in %.3f s wall: %.2fx real time (incl. model load)\n", whole.reached, whole.wall,
              whole.reached / whole.wall);
  if (!upright.failure.empty() && upright.reached < whole.reached) {
    const double wallUp = wallAt(whole, upright.reached);
    std::printf("  of which the first %.3f s (up to the fall of run 1): %.3f s wall, %.2fx; after it: %.2fx\n",
                upright.reached, wallUp, upright.reached / wallUp,
                (whole.reached - upright.reached) / std::max(1e-9, whole.wall - wallUp));
  }
  std::printf("  %zu samples at %g Hz, %ld control ticks\n", samples, sampleRate, ticks);
  std::printf("  %s\n", whole.integratorStats.empty() ? "(no integrator statistics: the run did not finish)"
                                                      : whole.integratorStats.c_str());
  std::printf("  recording digest %016llx\n", static_cast<unsigned long long>(recordingDigest(whole.recording)));
  audits = reportAudit("whole run", whole.recording) && audits;
  std::printf("target: 10x real time or faster on a 20 s run at 4 m/s with the audit holding\n");
  return audits ? 0 : 1;
}
