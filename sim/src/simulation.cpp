#include <Simbody.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "athletics/errors.hpp"
#include "athletics/hash.hpp"
#include "athletics/sim.hpp"
#include "controller/body_state.hpp"
#include "integrator/stage_integrator.hpp"
#include "model/controller_factory.hpp"
#include "model/human_system.hpp"

namespace athletics::sim {
namespace {

using namespace SimTK;

// Controllers run at a fixed rate that is a whole multiple of the sample rate, so samples
// fall on control ticks. Each tick costs about two force evaluations (the controllers' update
// and the fall check realize the state at the tick), so the rate is no higher than needed:
// at 1 kHz the ticks doubled the stand shot's run time.
constexpr double kMinControlRate = 240;  // Hz
// A segment other than the feet that presses on the ground with more than this is a fall.
constexpr double kFallContactForce = 5;   // N
// The pelvis below this fraction of its standing height is a fall.
constexpr double kFallPelvisFraction = 0.45;

void appendVec3(std::vector<double>& channel, const Vec3& v) { channel.insert(channel.end(), {v[0], v[1], v[2]}); }

std::string formatTime(double t) {
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << t;
  return text.str();
}

class Recorder {
 public:
  Recorder(sim::ShotSystem& shot, SimRecording& recording) : shot_(shot), recording_(recording) {
    for (const ActorModel& actor : shot.actors()) {
      ActorTrack track;
      track.name = actor.actor->name;
      track.model = actor.actor->model;
      track.behaviour = actor.actor->behaviour;
      track.mass = actor.mass;
      track.stateNames = actor.controller->stateMachine().names();
      for (const sim::SegmentDescription& segment : actor.description.segments) track.bodies.push_back({segment.name, {}, {}});
      for (std::size_t j = 0; j < actor.jointNames.size(); ++j) {
        JointTrack joint;
        joint.name = actor.jointNames[j];
        joint.dof = static_cast<int>(actor.jointDofs[j].size());
        for (int dof : actor.jointDofs[j]) joint.dofNames.push_back(actor.dofs[dof].description->name);
        track.joints.push_back(joint);
      }
      for (const sim::ContactHandle& contact : actor.contacts)
        track.contacts.push_back({contact.name, actor.description.segments[contact.segment].name, {}, {}});
      for (const sim::ActorController::Signal& signal : actor.controller->signals())
        track.signals.push_back({signal.name, signal.units, signal.description, {}});
      recording.actors.push_back(std::move(track));
    }
  }

  // Records one sample; the state must be realized to Stage::Acceleration.
  void record(const State& state) {
    // The controllers' signals first, so that a controller that samples another number of them
    // than it names stops the stage before anything of this sample is written.
    signalValues_.resize(shot_.actors().size());
    for (std::size_t a = 0; a < shot_.actors().size(); ++a) {
      const ActorModel& actor = shot_.actors()[a];
      actor.controller->sampleSignals(state, signalValues_[a]);
      if (signalValues_[a].size() != recording_.actors[a].signals.size())
        throw std::logic_error(actor.actor->name + ": the controller sampled " + std::to_string(signalValues_[a].size()) +
                               " signals, it names " + std::to_string(recording_.actors[a].signals.size()));
    }
    recording_.time.push_back(state.getTime());
    for (std::size_t a = 0; a < shot_.actors().size(); ++a) {
      const ActorModel& actor = shot_.actors()[a];
      ActorTrack& track = recording_.actors[a];
      const sim::CenterOfMass com = sim::actorCenterOfMass(shot_.matter(), actor, state);
      appendVec3(track.com, com.position);
      appendVec3(track.comVelocity, com.velocity);
      appendVec3(track.comAcceleration, sim::actorCenterOfMassAcceleration(shot_.matter(), actor, state));
      appendVec3(track.angularMomentum, sim::actorAngularMomentum(shot_.matter(), actor, state));
      appendVec3(track.disturbanceForce, shot_.disturbanceForce(actor, state.getTime()));

      shot_.contactForces(state, actor, contactForces_);
      Vec3 totalContact(0);
      for (std::size_t c = 0; c < actor.contacts.size(); ++c) {
        const sim::ContactHandle& contact = actor.contacts[c];
        const Vec3 center = actor.bodies[contact.segment].findStationLocationInGround(state, contact.centerInBody);
        appendVec3(track.contacts[c].position, center - Vec3(0, 0, contact.radius));
        appendVec3(track.contacts[c].force, contactForces_[c]);
        totalContact += contactForces_[c];
      }
      appendVec3(track.contactForce, totalContact);

      for (std::size_t b = 0; b < actor.bodies.size(); ++b) {
        const Transform& X_GB = actor.bodies[b].getBodyTransform(state);
        appendVec3(track.bodies[b].position, X_GB.p());
        const Quaternion quaternion = X_GB.R().convertRotationToQuaternion();
        track.bodies[b].orientation.insert(track.bodies[b].orientation.end(),
                                           {quaternion[0], quaternion[1], quaternion[2], quaternion[3]});
      }

      shot_.servoTorques(state, actor, torques_, commands_);
      for (std::size_t j = 0; j < actor.jointDofs.size(); ++j) {
        JointTrack& joint = track.joints[j];
        for (int dof : actor.jointDofs[j]) {
          const sim::DofHandle& handle = actor.dofs[dof];
          joint.angle.push_back(shot_.matter().getMobilizedBody(handle.body).getOneQ(state, handle.coordinate));
          joint.desired.push_back(commands_[dof].angle);
          joint.torque.push_back(torques_[dof]);
        }
      }
      track.state.push_back(actor.controller->stateMachine().current());
      for (std::size_t k = 0; k < signalValues_[a].size(); ++k) track.signals[k].values.push_back(signalValues_[a][k]);
    }
  }

  void finish() {
    for (std::size_t a = 0; a < shot_.actors().size(); ++a)
      recording_.actors[a].events = shot_.actors()[a].controller->stateMachine().events();
  }

 private:
  sim::ShotSystem& shot_;
  SimRecording& recording_;
  std::vector<Vec3> contactForces_;
  std::vector<double> torques_;
  std::vector<sim::ServoCommand> commands_;
  std::vector<std::vector<double>> signalValues_;  // [actor][signal], the sample being recorded
};

std::string describeControllerStates(const ShotSystem& shot) {
  std::string text;
  for (const ActorModel& actor : shot.actors())
    text += (text.empty() ? "" : ", ") + actor.actor->name + " in '" + actor.controller->stateMachine().currentName() + "'";
  return text;
}

// Stops the stage if an athlete has fallen or the state is no longer finite.
void checkForFalls(sim::ShotSystem& shot, const State& state) {
  std::vector<Vec3> forces;
  for (const ActorModel& actor : shot.actors()) {
    const std::string who = "actor '" + actor.actor->name + "' (" + actor.actor->behaviour + ", state '" +
                            actor.controller->stateMachine().currentName() + "') at t = " + formatTime(state.getTime()) + " s";
    const Vec3 pelvis = actor.bodies[0].getBodyOriginLocation(state);
    if (!pelvis.isFinite()) throw RunError(who + ": the simulation became non-finite (NaN)");
    if (actor.actor->allowFall) continue;
    if (pelvis[2] < kFallPelvisFraction * actor.bodyOriginInModel[0][2])
      throw RunError(who + ": fell: the pelvis dropped to " + formatTime(pelvis[2]) +
                     " m; set allow_fall: true on the actor if the shot wants the fall");
    shot.contactForces(state, actor, forces);
    for (std::size_t c = 0; c < actor.contacts.size(); ++c) {
      const int segment = actor.contacts[c].segment;
      const bool isFoot = std::find(actor.footSegments.begin(), actor.footSegments.end(), segment) != actor.footSegments.end();
      if (isFoot || actor.controller->allowsGroundContact(segment)) continue;
      if (forces[c].norm() > kFallContactForce)
        throw RunError(who + ": fell: '" + actor.description.segments[segment].name + "' touched the ground (contact '" +
                       actor.contacts[c].name + "'); set allow_fall: true on the actor if the shot wants the fall");
    }
  }
}

}  // namespace
}  // namespace athletics::sim

namespace athletics {

using namespace SimTK;

SimRecording runSimulation(const Shot& shot, const SimConfig& config) {
  sim::ShotSystem system(shot, config.projectRoot);
  State state = system.makeInitialState();

  SimRecording recording;
  recording.toolVersion = ATHLETICS_VERSION;
  recording.shotName = shot.name;
  recording.inputHash = config.inputHash.empty() ? simInputHash(shot, config.projectRoot) : config.inputHash;
  recording.sampleRate = shot.sim.sampleRate;
  sim::Recorder recorder(system, recording);

  const int ticksPerSample = std::max(1, static_cast<int>(std::ceil(sim::kMinControlRate / shot.sim.sampleRate)));
  const long samples = static_cast<long>(std::floor(shot.duration() * shot.sim.sampleRate + 1e-9)) + 1;

  // Implicit (BDF, Newton) integration: stiff ground contact, sticking friction and servo
  // damping on light distal segments make explicit methods take ~50 µs steps; BDF takes
  // millisecond steps on the same system (measured: BENCHMARKS.md). The stage drives CPodes
  // itself (sim::StageIntegrator), with CPodesIntegrator's settings.
  // BDF order at most 2 (A-stable): contact making and breaking and the controllers' state
  // changes keep the solution only piecewise smooth, and the higher orders spent more force
  // evaluations than they saved (stand shot: 18.0k → 14.4k evaluations, −13 % run time).
  sim::StageIntegrator integrator(system.system(), shot.sim.accuracy, 2, shot.sim.newtonConvergence);
  integrator.initialize(state);

  // A failed step is first retried from the last accepted state with the integrator started
  // afresh (order 1, a new Jacobian and step size), at most this many times per run: a still
  // stand made CPodes' error test fail down to its minimum step (h 1.3e-6 s; round 9 saw it
  // as a heel's load went to 0), and the restarted integrator went on through it
  // (docs/running.md, round 18). Nothing about the motion changes: the state is the one the
  // integrator had accepted.
  constexpr int kMaxIntegratorRestarts = 8;
  int restarts = 0;
  try {
    system.system().realize(integrator.getState(), Stage::Acceleration);
    recorder.record(integrator.getState());
    for (long sample = 1; sample < samples; ++sample) {
      for (int tick = 1; tick <= ticksPerSample; ++tick) {
        const double t = (sample - 1 + static_cast<double>(tick) / ticksPerSample) / shot.sim.sampleRate;
        // stepTo may stop short of the tick (CPodes' limit of internal steps per call, with
        // its progress kept): a few returns short are normal, a stall is a failure.
        for (int attempt = 0; attempt < 4 && integrator.getTime() < t - 1e-12; ++attempt) {
          // A failed step (CPodes: the error test failed down to its minimum step) that the
          // restarts above do not get past is the run's failure, reported with the time and
          // the controllers' states like a fall, so that what was simulated up to it is kept
          // for inspection; not an internal error.
          try {
            integrator.stepTo(t);
          } catch (const SimTK::Exception::Base& failure) {
            if (restarts < kMaxIntegratorRestarts) {
              ++restarts;
              const State resume = integrator.getState();
              integrator.initialize(resume);
              --attempt;  // a restart is not a stall: the restarts' own bound ends the loop
              continue;
            }
            std::string reason = failure.getMessageText();
            std::replace(reason.begin(), reason.end(), '\n', ' ');
            while (!reason.empty() && reason.back() == ' ') reason.pop_back();
            throw RunError("the integrator failed at t = " + sim::formatTime(integrator.getTime()) + " s (" + reason +
                           "; states: " + sim::describeControllerStates(system) + ")");
          }
        }
        if (integrator.getTime() < t - 1e-12)
          throw RunError("integration stopped at t = " + sim::formatTime(integrator.getTime()) +
                         " s: the integrator could not reach the next control tick (states: " +
                         sim::describeControllerStates(system) + ")");
        const State& current = integrator.getState();
        for (sim::ActorModel& actor : system.actors()) actor.controller->update(current);
        sim::checkForFalls(system, current);
      }
      system.system().realize(integrator.getState(), Stage::Acceleration);
      recorder.record(integrator.getState());
      if (config.progress) config.progress(integrator.getTime(), shot.duration());
    }
  } catch (const RunError&) {
    recorder.finish();
    if (config.recordingOnFailure) *config.recordingOnFailure = recording;
    throw;
  }
  recorder.finish();
  // A diagnostic for tuning speed (sim/README.md): the integrator's work for this run.
  if (std::getenv("ATHLETICS_SIM_STATS"))
    std::fprintf(stderr,
                 "integrator: %d steps taken, %d error-test failures, %d Newton convergence failures, %d force evaluations, %d restarts\n",
                 integrator.stepsTaken(), integrator.errorTestFailures(), integrator.convergenceFailures(), integrator.evaluations(),
                 restarts);
  return recording;
}

std::string simInputHash(const Shot& shot, const std::string& projectRoot) {
  Hasher hasher(projectRoot);
  hasher.add("format", "sim cache " + std::to_string(kSimCacheFormatVersion));
  hasher.add("tool", ATHLETICS_VERSION);
  // The program itself: a rebuilt controller gives other motion from the same shot, so a
  // cache made by another build is stale. (Linux: the running executable.)
  if (std::filesystem::exists("/proc/self/exe")) hasher.add("program", sha256FileHex("/proc/self/exe"));
  hasher.add("shot", simInputsCanonical(shot));
  std::set<std::string> models, behaviours;
  for (const Actor& actor : shot.actors) {
    models.insert(actor.model);
    behaviours.insert(actor.behaviour);
  }
  bool configured = false;
  for (const Actor& actor : shot.actors) configured = configured || !actor.configuration.empty();
  for (const std::string& model : models) {
    for (const std::string& file : sim::modelSourceFiles(projectRoot + "/assets/models/" + model + "/model.yaml"))
      hasher.addFile(file);
  }
  if (configured) hasher.addFile(projectRoot + "/assets/models/configurations.yaml");
  for (const std::string& behaviour : behaviours)
    for (const std::string& file : sim::behaviourDataFiles(behaviour, projectRoot)) hasher.addFile(file);
  return hasher.hexDigest();
}

}  // namespace athletics
