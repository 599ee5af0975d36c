// Builds the Simbody system of a shot: the ground, one multibody human per actor (joints as
// mobilizers, joint limits, PD servos), compliant contact, gravity and the shot's scripted
// disturbances. Nothing else acts on an athlete from outside.
#pragma once

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

#include "athletics/shot.hpp"
#include "controller/state_machine.hpp"
#include "model/model_description.hpp"

namespace athletics::sim {

// Inside the sim stage, vectors are Simbody's (athletics::Vec3, the shot's plain array, is
// converted at the boundary).
using SimTK::Vec2;
using SimTK::Vec3;

// One controlled DOF: which mobilizer coordinate it is, and its description (limits, gains).
struct DofHandle {
  SimTK::MobilizedBodyIndex body;
  int coordinate = 0;            // index into the mobilizer's q (and u: q̇ = u for these joints)
  int joint = 0;                 // index into ActorModel::joints
  const DofDescription* description = nullptr;
  // The coordinate's place in the matter subsystem's q and u, for the servo force, which reads
  // and applies all of them in every force evaluation. Set by ShotSystem's constructor from the
  // default Model-stage choices (a quaternion for the pelvis's Free mobilizer); a state with
  // other Model-stage choices (setUseEulerAngles) has another layout.
  SimTK::QIndex q;
  SimTK::UIndex u;
};

// What the servos are told, per DOF, by a controller (equation 7).
struct ServoCommand {
  double angle = 0;              // θd, rad
  double velocity = 0;           // θ̇d, rad/s
  double kp = 0, kd = 0;         // N·m/rad, N·m·s/rad
  // Extra torque bounds a controller may impose inside the model's ±torque_limit (e.g. what
  // a planted foot can transmit without tipping), N·m.
  double minTorque = -SimTK::Infinity, maxTorque = SimTK::Infinity;
};

// A controller computes every DOF's servo command from the state. It is evaluated inside the
// force calculation, so its output must be a continuous function of the state and time
// between discrete update() calls (desired values move along smooth trajectories).
class ActorController {
 public:
  explicit ActorController(std::vector<std::string> stateNames, int initialState = 0)
      : machine_(std::move(stateNames), initialState) {}
  virtual ~ActorController() = default;
  virtual void command(const SimTK::State& state, std::vector<ServoCommand>& commands) const = 0;
  // Called at every control tick (Stage::Velocity); may change the state machine's state.
  virtual void update(const SimTK::State& state) = 0;
  // Segments other than the feet that may touch the ground without it being a fall.
  virtual bool allowsGroundContact(int segment) const { (void)segment; return false; }
  // The controller's own signals, recorded with the motion (actors/NAME/controller/ in the sim
  // cache): what it aims for and what it adapts. Fixed for the run; none by default.
  struct Signal {
    std::string name, units, description;
  };
  virtual std::vector<Signal> signals() const { return {}; }
  // Their values at this state (realized to Stage::Acceleration, after this tick's update), in
  // the order of signals(). Reads only: recording must not change the motion.
  virtual void sampleSignals(const SimTK::State& state, std::vector<double>& values) const {
    (void)state;
    values.clear();
  }
  const StateMachine& stateMachine() const { return machine_; }

 protected:
  StateMachine machine_;
};

struct ContactHandle {
  std::string name;
  int segment = -1;
  SimTK::MobilizedBodyIndex body;
  SimTK::ContactSurfaceIndex surface;
  SimTK::Vec3 centerInBody;      // m
  double radius = 0;
};

struct ActorModel {
  const Actor* actor = nullptr;
  ModelDescription description;
  std::vector<SimTK::MobilizedBody> bodies;        // [segments], same order as description
  std::vector<SimTK::Vec3> bodyOriginInModel;      // [segments] m, body frame origin, reference pose
  std::vector<DofHandle> dofs;                     // [dof] in model order
  std::vector<std::string> jointNames;             // [joints]
  std::vector<std::vector<int>> jointDofs;         // [joints][dof of joint] -> index into dofs
  std::vector<ContactHandle> contacts;
  std::vector<int> footSegments;                   // segments whose ground contact is support
  std::unique_ptr<ActorController> controller;
  double mass = 0;

  int dofIndex(const std::string& dofName) const;  // -1 if absent
};

class ShotSystem {
 public:
  ShotSystem(const Shot& shot, const std::string& projectRoot);
  ShotSystem(const ShotSystem&) = delete;
  ShotSystem& operator=(const ShotSystem&) = delete;

  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::CompliantContactSubsystem& contact() const { return contact_; }
  const SimTK::ContactTrackerSubsystem& tracker() const { return tracker_; }
  std::vector<ActorModel>& actors() { return actors_; }
  const std::vector<ActorModel>& actors() const { return actors_; }

  // The system's default state with every actor in its start pose: the controller's initial
  // desired angles, heading from the shot, lowered so the feet rest on the ground.
  SimTK::State makeInitialState();

  // Servo torques (after the torque limit) of an actor at this state, [dof] N·m.
  void servoTorques(const SimTK::State& state, const ActorModel& actor, std::vector<double>& torques,
                    std::vector<ServoCommand>& commands) const;
  // Sum of scripted disturbance forces on an actor at time t, N, world frame.
  SimTK::Vec3 disturbanceForce(const ActorModel& actor, double time) const;
  // Ground force on each of the actor's contact spheres at this state (Dynamics stage).
  void contactForces(const SimTK::State& state, const ActorModel& actor,
                     std::vector<SimTK::Vec3>& forceOnSphere) const;

 private:
  void addActor(const Actor& actor, const std::string& projectRoot);
  // An athlete that starts in motion: centre of mass at `velocity` (world), no angular
  // momentum, loaded foot spheres at rest. Needs the pose set (Stage::Position).
  void setStartVelocity(SimTK::State& state, const ActorModel& actor, const SimTK::Vec3& velocity) const;

  const Shot& shot_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::ContactTrackerSubsystem tracker_;
  SimTK::CompliantContactSubsystem contact_;
  std::vector<ActorModel> actors_;
};

}  // namespace athletics::sim
