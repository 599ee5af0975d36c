#include "model/human_system.hpp"

#include <algorithm>
#include <cmath>

#include "athletics/errors.hpp"
#include "controller/body_state.hpp"
#include "model/controller_factory.hpp"

namespace athletics::sim {
namespace {

using namespace SimTK;

Vec3 toVec3(const Vec3d& v) { return Vec3(v[0], v[1], v[2]); }

// The mobilizer frame whose first axes are the joint's DOF axes, so that Pin (about z),
// Universal (x then y) and Gimbal (x, y, z body-fixed) rotate about exactly the model's axes.
Rotation mobilizerAxes(const JointDescription& joint, const std::string& file) {
  const auto axis = [&](int i) { return toVec3(joint.dofs[i].axis); };
  switch (joint.dofs.size()) {
    case 1:
      return Rotation(UnitVec3(axis(0)), ZAxis);
    case 2: {
      const Vec3 a = axis(0), b = axis(1);
      if (std::abs(dot(a, b)) > 1e-9)
        throw InputError({file, 0, 0}, "joint " + joint.name, "the two DOF axes must be perpendicular");
      Mat33 columns;
      columns.col(0) = a;
      columns.col(1) = b;
      columns.col(2) = cross(a, b);
      return Rotation(columns, true);
    }
    default: {
      const Vec3 a = axis(0), b = axis(1), c = axis(2);
      if ((cross(a, b) - c).norm() > 1e-9)
        throw InputError({file, 0, 0}, "joint " + joint.name,
                         "three DOF axes a, b, c must be right-handed (c = a x b), e.g. [x, y, z] or [y, x, -z]");
      Mat33 columns;
      columns.col(0) = a;
      columns.col(1) = b;
      columns.col(2) = c;
      return Rotation(columns, true);
    }
  }
}

SimTK::MassProperties massPropertiesInBody(const athletics::MassProperties& mesh, const Vec3& bodyOriginInModel) {
  const Vec3 com = toVec3(mesh.centerOfMass) - bodyOriginInModel;
  const auto& I = mesh.inertiaAboutCom;
  const Inertia central(SymMat33(I[0], I[3], I[4], I[6], I[7], I[8]));
  return SimTK::MassProperties(mesh.mass, com, central.shiftFromMassCenter(com, mesh.mass));
}

// Equation 7 for every actor's DOF: τ = kp(θd − θ) + kd(θ̇d − θ̇), clamped to the torque limit.
class ServoForce : public Force::Custom::Implementation {
 public:
  explicit ServoForce(const ShotSystem& shot) : shot_(shot) {}
  void calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const override {
    for (const ActorModel& actor : shot_.actors()) {
      shot_.servoTorques(state, actor, torques_, commands_);
      // What MobilizedBody::applyOneMobilityForce adds, without its per-call index lookup.
      for (std::size_t i = 0; i < actor.dofs.size(); ++i) mobilityForces[actor.dofs[i].u] += torques_[i];
    }
  }
  Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  const ShotSystem& shot_;
  mutable std::vector<double> torques_;
  mutable std::vector<ServoCommand> commands_;
};

// The shot's scripted pushes, at each body's centre of mass (world-frame force).
class DisturbanceForce : public Force::Custom::Implementation {
 public:
  explicit DisturbanceForce(const ShotSystem& shot, const Shot& description) : shot_(shot), description_(description) {}
  void calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const override {
    for (const Disturbance& push : description_.disturbances) {
      if (state.getTime() < push.start || state.getTime() >= push.start + push.duration) continue;
      for (const ActorModel& actor : shot_.actors()) {
        if (actor.actor->name != push.actor) continue;
        const int segment = actor.description.segmentIndex(push.body);
        const MobilizedBody& body = actor.bodies[segment];
        body.applyForceToBodyPoint(state, body.getBodyMassCenterStation(state), toVec3(push.force), bodyForces);
      }
    }
  }
  Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  const ShotSystem& shot_;
  const Shot& description_;
};

// Joint-limit stops are stiff rotational springs; softer than the ground so they do not set
// the step size, stiff enough to hold a limb at its limit against its servo.
constexpr double kLimitStiffness = 2000;   // N·m/rad
constexpr double kLimitDissipation = 1.0;  // s/rad (Hunt–Crossley-style)

// Contact spheres are much stiffer than the ground so the ground material sets the contact's
// effective stiffness and dissipation (Simbody combines the two in series).
constexpr double kSphereStiffnessFactor = 1000;

// Simbody's friction is viscous below this slip speed. A planted foot must not creep, so it
// is small; the stiffness that follows is what the implicit integrator is for.
// Deepest the feet may be pressed into the ground at the start (m): far beyond the few mm
// body weight needs on any allowed ground stiffness.
constexpr double kMaxSettleDepth = 0.05;

constexpr double kStictionTransitionVelocity = 1e-2;  // m/s; measured creep of a planted foot: ~0.1 mm/s

}  // namespace

int ActorModel::dofIndex(const std::string& dofName) const {
  for (std::size_t i = 0; i < dofs.size(); ++i)
    if (dofs[i].description->name == dofName) return static_cast<int>(i);
  return -1;
}

ShotSystem::ShotSystem(const Shot& shot, const std::string& projectRoot)
    : shot_(shot), matter_(system_), forces_(system_), tracker_(system_), contact_(system_, tracker_) {
  actors_.reserve(shot.actors.size());  // controllers keep references to their ActorModel
  Force::Gravity(forces_, matter_, Vec3(0, 0, -9.80665));

  const Environment& env = shot.environment;
  // Hunt–Crossley compliant ground, the plane z = 0. Simbody's HalfSpace occupies x > 0 of
  // its frame: rotate it so its outward normal (−x) points up (+z).
  const ContactMaterial ground(env.groundStiffness, env.groundDissipation, env.staticFriction,
                               env.dynamicFriction, env.viscousFriction);
  matter_.Ground().updBody().addContactSurface(
      Transform(Rotation(Pi / 2, YAxis), Vec3(0)), ContactSurface(ContactGeometry::HalfSpace(), ground));
  contact_.setTransitionVelocity(kStictionTransitionVelocity);

  for (const Actor& actor : shot.actors) addActor(actor, projectRoot);

  Force::Custom(forces_, new ServoForce(*this));
  if (!shot.disturbances.empty()) Force::Custom(forces_, new DisturbanceForce(*this, shot));
  // The default state is realized through Stage::Model, where the q and u layout is fixed.
  const State& defaults = system_.realizeTopology();
  for (ActorModel& model : actors_)
    for (DofHandle& dof : model.dofs) {
      const MobilizedBody& body = matter_.getMobilizedBody(dof.body);
      dof.q = QIndex(body.getFirstQIndex(defaults) + dof.coordinate);
      dof.u = UIndex(body.getFirstUIndex(defaults) + dof.coordinate);
    }
}

void ShotSystem::addActor(const Actor& actor, const std::string& projectRoot) {
  ActorModel model;
  model.actor = &actor;
  model.description = loadModelDescription(projectRoot + "/assets/models/" + actor.model + "/model.yaml");
  if (!actor.configuration.empty())
    applyConfiguration(model.description, projectRoot + "/assets/models/configurations.yaml", actor.configuration);
  const ModelDescription& description = model.description;
  const std::string& file = description.file;
  model.mass = description.totalMass;

  const Environment& env = shot_.environment;
  const ContactMaterial sphereMaterial(env.groundStiffness * kSphereStiffnessFactor, env.groundDissipation,
                                       env.staticFriction, env.dynamicFriction, env.viscousFriction);
  // One clique per actor: an athlete's own spheres never collide with each other.
  const ContactCliqueId clique = ContactSurface::createNewContactClique();

  for (std::size_t s = 0; s < description.segments.size(); ++s) {
    const SegmentDescription& segment = description.segments[s];
    const Vec3 origin = segment.parent < 0 ? toVec3(segment.massProperties.centerOfMass) : toVec3(segment.joint.position);
    model.bodyOriginInModel.push_back(origin);
    Body::Rigid body(massPropertiesInBody(segment.massProperties, origin));

    if (segment.parent < 0) {
      model.bodies.push_back(MobilizedBody::Free(matter_.updGround(), Transform(), body, Transform()));
      continue;
    }
    const JointDescription& joint = segment.joint;
    MobilizedBody& parent = model.bodies[segment.parent];
    if (joint.dofs.empty()) {  // welded by the configuration: part of its parent
      const Transform X_PF(Rotation(), origin - model.bodyOriginInModel[segment.parent]);
      model.bodies.push_back(MobilizedBody::Weld(parent, X_PF, body, Transform()));
      continue;
    }
    const Rotation R = mobilizerAxes(joint, file);
    const Transform X_PF(R, origin - model.bodyOriginInModel[segment.parent]);
    const Transform X_BM(R, Vec3(0));
    MobilizedBody mobod;
    switch (joint.dofs.size()) {
      case 1: mobod = MobilizedBody::Pin(parent, X_PF, body, X_BM); break;
      case 2: mobod = MobilizedBody::Universal(parent, X_PF, body, X_BM); break;
      default: mobod = MobilizedBody::Gimbal(parent, X_PF, body, X_BM); break;
    }
    const int jointIndex = static_cast<int>(model.jointNames.size());
    model.jointNames.push_back(joint.name);
    model.jointDofs.emplace_back();
    for (std::size_t d = 0; d < joint.dofs.size(); ++d) {
      const DofDescription& dof = joint.dofs[d];
      model.jointDofs.back().push_back(static_cast<int>(model.dofs.size()));
      model.dofs.push_back({mobod.getMobilizedBodyIndex(), static_cast<int>(d), jointIndex, &dof, {}, {}});  // q, u: set once the system is built
      Force::MobilityLinearStop(forces_, mobod, MobilizerQIndex(static_cast<int>(d)), kLimitStiffness,
                                kLimitDissipation, dof.minRad, dof.maxRad);
    }
    model.bodies.push_back(mobod);
  }

  for (const ContactSphere& sphere : description.contacts) {
    MobilizedBody& body = model.bodies[sphere.segment];
    const Vec3 center = toVec3(sphere.center) - model.bodyOriginInModel[sphere.segment];
    ContactSurface surface(ContactGeometry::Sphere(sphere.radius), sphereMaterial);
    surface.joinClique(clique);
    const int indexOnBody = body.updBody().addContactSurface(Transform(center), surface);
    ContactHandle handle;
    handle.name = sphere.name;
    handle.segment = sphere.segment;
    handle.body = body.getMobilizedBodyIndex();
    handle.centerInBody = center;
    handle.radius = sphere.radius;
    handle.surface = ContactSurfaceIndex(indexOnBody);  // resolved to the tracker's index later
    model.contacts.push_back(handle);
  }
  for (const char* foot : {"foot_l", "foot_r", "toes_l", "toes_r"})
    if (description.segmentIndex(foot) >= 0) model.footSegments.push_back(description.segmentIndex(foot));
  actors_.push_back(std::move(model));
  actors_.back().controller = makeController(actors_.back(), matter_, projectRoot);
}

// The paper's "estimated initial conditions" of an athlete already in motion: its centre of
// mass moves at `velocity`, its angular momentum about the centre of mass is zero, and every
// foot sphere that carries load is at rest on the ground (giving every body the same velocity
// instead makes the planted foot slide, and the friction that stops it pitches the body
// forward). Of all generalized speeds u that satisfy these linear constraints A u = b, it takes
// the one nearest in kinetic energy to u0 (the pelvis, and so every body, at `velocity`):
//   u = u0 + M⁻¹Aᵀ λ,  (A M⁻¹ Aᵀ) λ = b − A u0,
// the velocity change that impulses at those constraints would make. The constraint rows are
// redundant when several spheres of one foot touch, so λ is a least-squares solution.
void ShotSystem::setStartVelocity(State& state, const ActorModel& actor, const Vec3& velocity) const {
  system_.realize(state, Stage::Dynamics);
  std::vector<Vec3> forces;
  contactForces(state, actor, forces);
  std::vector<std::size_t> planted;
  for (std::size_t c = 0; c < actor.contacts.size(); ++c)
    if (forces[c][2] > 1.0) planted.push_back(c);

  // The actor's own mobilities (the other actors' columns of A are zero). The speeds are set
  // through MobilizedBody, not State::updU(): the latter's inline code, instantiated here,
  // does not match the layout of Debian's Simbody build and crashes later realizations.
  struct Mobility { const MobilizedBody* body; int coordinate; int index; };
  std::vector<Mobility> mine;
  for (const MobilizedBody& body : actor.bodies)
    for (int k = 0; k < body.getNumU(state); ++k) mine.push_back({&body, k, int(body.getFirstUIndex(state)) + k});
  const auto setSpeeds = [&](const Vector& u) {
    for (const Mobility& m : mine) m.body->setOneU(state, m.coordinate, u[m.index]);
    system_.realize(state, Stage::Velocity);
  };

  // The constraint rows, evaluated for any u (they are linear and homogeneous in u).
  const int nu = matter_.getNumMobilities();
  const int rows = 6 + 3 * static_cast<int>(planted.size());
  const auto evaluate = [&](const Vector& u) {
    setSpeeds(u);
    Vector c(rows);
    const Vec3 comVelocity = actorCenterOfMass(matter_, actor, state).velocity;
    const Vec3 momentum = actorAngularMomentum(matter_, actor, state);
    for (int k = 0; k < 3; ++k) { c[k] = comVelocity[k]; c[3 + k] = momentum[k]; }
    for (std::size_t i = 0; i < planted.size(); ++i) {
      const ContactHandle& contact = actor.contacts[planted[i]];
      const Vec3 v = matter_.getMobilizedBody(contact.body).findStationVelocityInGround(state, contact.centerInBody);
      for (int k = 0; k < 3; ++k) c[6 + 3 * static_cast<int>(i) + k] = v[k];
    }
    return c;
  };
  Matrix A(rows, nu, 0.0);
  for (const Mobility& m : mine) {
    Vector unit(nu, 0.0);
    unit[m.index] = 1;
    A(m.index) = evaluate(unit);
  }
  setSpeeds(Vector(nu, 0.0));
  actor.bodies[0].setUToFitLinearVelocity(state, velocity);
  Vector u0(nu, 0.0);
  for (const Mobility& m : mine) u0[m.index] = m.body->getOneU(state, m.coordinate);
  Vector b(rows, 0.0);
  for (int k = 0; k < 3; ++k) b[k] = velocity[k];

  Matrix MinvAt(nu, rows);  // M⁻¹Aᵀ, column by column
  system_.realize(state, Stage::Position);
  matter_.realizeArticulatedBodyInertias(state);  // what multiplyByMInv works from
  for (int r = 0; r < rows; ++r) {
    const Vector row = ~A[r];
    Vector column;
    matter_.multiplyByMInv(state, row, column);
    MinvAt(r) = column;
  }
  const Matrix K = A * MinvAt;
  Vector lambda;
  FactorQTZ(K, 1e-10).solve(b - A * u0, lambda);
  setSpeeds(u0 + MinvAt * lambda);
}

State ShotSystem::makeInitialState() {
  State state = system_.getDefaultState();
  std::vector<ServoCommand> commands;
  for (ActorModel& actor : actors_) {
    // Resolve each sphere's index among all the tracker's surfaces.
    for (ContactHandle& contact : actor.contacts)
      contact.surface = tracker_.getContactSurfaceIndex(contact.body, static_cast<int>(contact.surface));

    // Joints at the controller's initial desired angles.
    actor.controller->command(state, commands);
    for (std::size_t i = 0; i < actor.dofs.size(); ++i) {
      const DofHandle& dof = actor.dofs[i];
      const DofDescription& d = *dof.description;
      const double angle = std::clamp(commands[i].angle, d.minRad, d.maxRad);
      matter_.getMobilizedBody(dof.body).setOneQ(state, dof.coordinate, angle);
    }
    const Actor& shotActor = *actor.actor;
    const Rotation heading(shotActor.startHeadingRad, ZAxis);
    const Vec3 pelvisOrigin = actor.bodyOriginInModel[0];
    const Vec3 start(shotActor.startPosition[0], shotActor.startPosition[1], 0);
    actor.bodies[0].setQToFitTransform(state, Transform(heading, start + heading * Vec3(0, 0, pelvisOrigin[2])));
    system_.realize(state, Stage::Position);
    // Lower (or raise) the athlete until its lowest sphere just touches z = 0.
    double lowest = Infinity;
    for (const ContactHandle& contact : actor.contacts) {
      const Vec3 center = matter_.getMobilizedBody(contact.body).findStationLocationInGround(state, contact.centerInBody);
      lowest = std::min(lowest, center[2] - contact.radius);
    }
    // Then press the athlete into the compliant ground until the contacts carry its weight, so
    // the shot does not open with a drop onto unloaded feet (bisection on the depth; the
    // contact force grows monotonically with it).
    const auto placeAtDepth = [&](double depth) {
      actor.bodies[0].setQToFitTransform(
          state, Transform(heading, start + heading * Vec3(0, 0, pelvisOrigin[2]) - Vec3(0, 0, lowest + depth)));
      system_.realize(state, Stage::Dynamics);
    };
    const double weight = actor.mass * 9.80665;
    std::vector<Vec3> forces;
    double shallow = 0, deep = kMaxSettleDepth;
    for (int iteration = 0; iteration < 40; ++iteration) {
      const double depth = 0.5 * (shallow + deep);
      placeAtDepth(depth);
      contactForces(state, actor, forces);
      double support = 0;
      for (const Vec3& f : forces) support += f[2];
      (support < weight ? shallow : deep) = depth;
    }
    placeAtDepth(0.5 * (shallow + deep));
    // A shot may start its athlete already moving (the runner's estimated initial conditions).
    if (shotActor.startSpeed != 0) setStartVelocity(state, actor, heading * Vec3(shotActor.startSpeed, 0, 0));
  }
  system_.realize(state, Stage::Position);
  for (ActorModel& actor : actors_) actor.controller->update(state);
  return state;
}

void ShotSystem::servoTorques(const State& state, const ActorModel& actor, std::vector<double>& torques,
                              std::vector<ServoCommand>& commands) const {
  actor.controller->command(state, commands);
  torques.resize(actor.dofs.size());
  // The whole q and u once, not MobilizedBody::getOneQ/getOneU per DOF (each looks up the
  // mobilizer's slot in the state cache). A plain read of the State's vectors: its inline
  // code that touches cache entries (State::updU() and the like) must not be used here (see
  // setStartVelocity), but these getters only return a member.
  const Vector& qs = matter_.getQ(state);
  const Vector& us = matter_.getU(state);
  for (std::size_t i = 0; i < actor.dofs.size(); ++i) {
    const DofHandle& dof = actor.dofs[i];
    const double angle = qs[dof.q];
    const double rate = us[dof.u];
    const ServoCommand& c = commands[i];
    const double tau = c.kp * (c.angle - angle) + c.kd * (c.velocity - rate);  // equation 7
    const double limit = dof.description->torqueLimit;
    torques[i] = std::clamp(tau, std::max(-limit, c.minTorque), std::min(limit, c.maxTorque));
  }
}

Vec3 ShotSystem::disturbanceForce(const ActorModel& actor, double time) const {
  Vec3 total(0);
  for (const Disturbance& push : shot_.disturbances)
    if (push.actor == actor.actor->name && time >= push.start && time < push.start + push.duration)
      total += toVec3(push.force);
  return total;
}

void ShotSystem::contactForces(const State& state, const ActorModel& actor, std::vector<Vec3>& forceOnSphere) const {
  forceOnSphere.assign(actor.contacts.size(), Vec3(0));
  const ContactSnapshot& snapshot = tracker_.getActiveContacts(state);
  const int n = contact_.getNumContactForces(state);
  for (int i = 0; i < n; ++i) {
    const ContactForce& force = contact_.getContactForce(state, i);
    const Contact& contact = snapshot.getContactById(force.getContactId());
    for (std::size_t k = 0; k < actor.contacts.size(); ++k) {
      // Force on surface 2; surface 1 is then the other body. Sign from the body's viewpoint.
      if (contact.getSurface2() == actor.contacts[k].surface) forceOnSphere[k] += force.getForceOnSurface2()[1];
      if (contact.getSurface1() == actor.contacts[k].surface) forceOnSphere[k] -= force.getForceOnSurface2()[1];
    }
  }
}

}  // namespace athletics::sim
