// sim/src/model/human_system.cpp: the Simbody system of a shot has the model's bodies, DOF,
// masses and sign conventions, starts with the feet on the ground, and applies the shot's
// pushes only while they last.
#include "model/human_system.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "controller/body_state.hpp"
#include "run_test_shot.hpp"
#include "sim_test_support.hpp"

namespace athletics::sim {
namespace {

using namespace SimTK;
using testing_support::loadTestShot;
using testing_support::sourceDir;

// A shot's Simbody system; the Shot must outlive it.
struct Built {
  explicit Built(const std::string& modelName) : shot(loadTestShot("push_stand.yaml")) {
    shot.actors[0].model = modelName;
    shot.disturbances.clear();
    system = std::make_unique<ShotSystem>(shot, sourceDir());
  }
  Shot shot;
  std::unique_ptr<ShotSystem> system;
  ActorModel& actor() { return system->actors()[0]; }
  int segment(const std::string& name) { return actor().description.segmentIndex(name); }
  const MobilizedBody& body(const std::string& name) { return actor().bodies.at(segment(name)); }
  // The reference pose (every joint angle 0), pelvis at the ground origin.
  State referenceState() {
    State state = system->system().getDefaultState();
    system->system().realize(state, Stage::Position);
    return state;
  }
  void setDof(State& state, const std::string& dofName, double angle) {
    const int index = actor().dofIndex(dofName);
    ASSERT_GE(index, 0) << dofName;
    const DofHandle& dof = actor().dofs[index];
    system->matter().getMobilizedBody(dof.body).setOneQ(state, dof.coordinate, angle);
    system->system().realize(state, Stage::Position);
  }
  Vec3 origin(const State& state, const std::string& bodyName) { return body(bodyName).getBodyOriginLocation(state); }
  Vec3 station(const State& state, const std::string& bodyName, const Vec3& pointInModel) {
    return body(bodyName).findStationLocationInGround(state, pointInModel - actor().bodyOriginInModel[segment(bodyName)]);
  }
};

class HumanSystem : public ::testing::TestWithParam<std::string> {};

TEST_P(HumanSystem, BodiesAndDofs) {
  Built built(GetParam());
  ActorModel& actor = built.actor();
  const std::size_t segments = actor.description.segments.size();
  EXPECT_EQ(segments, GetParam() == "man" ? 17u : 15u);
  EXPECT_EQ(built.system->matter().getNumBodies(), static_cast<int>(segments) + 1);  // + Ground
  EXPECT_EQ(actor.bodies.size(), segments);
  EXPECT_EQ(actor.dofs.size(), 30u);
  const State state = built.referenceState();
  EXPECT_EQ(state.getNU(), 6 + 30);  // free pelvis + the controlled DOF
  EXPECT_EQ(actor.jointNames.size(), segments - 1);
  int jointDofs = 0;
  for (const auto& dofs : actor.jointDofs) jointDofs += static_cast<int>(dofs.size());
  EXPECT_EQ(jointDofs, 30);
  EXPECT_EQ(actor.contacts.size(), actor.description.contacts.size());
  EXPECT_EQ(actor.footSegments.size(), GetParam() == "man" ? 4u : 2u);
  EXPECT_NE(actor.controller, nullptr);
}

TEST_P(HumanSystem, MassAndCentreOfMassMatchTheMeshes) {
  Built built(GetParam());
  const ActorModel& actor = built.actor();
  const State state = built.referenceState();
  EXPECT_NEAR(built.system->matter().calcSystemMass(state), actor.description.totalMass, 1e-9);
  EXPECT_NEAR(actor.mass, actor.description.totalMass, 1e-12);
  // In the reference state the pelvis frame sits at the ground origin, so the model-frame COM
  // of the meshes is the system COM shifted by the pelvis frame's model position.
  Vec3 meshCom(0);
  for (const SegmentDescription& segment : actor.description.segments) {
    const auto& c = segment.massProperties.centerOfMass;
    meshCom += segment.massProperties.mass * Vec3(c[0], c[1], c[2]);
  }
  meshCom /= actor.description.totalMass;
  const Vec3 simCom = built.system->matter().calcSystemMassCenterLocationInGround(state) + actor.bodyOriginInModel[0];
  EXPECT_LT((simCom - meshCom).norm(), 1e-9) << simCom << " vs " << meshCom;
  // Each body's inertia about its own mass centre equals the mesh's.
  for (std::size_t s = 0; s < actor.bodies.size(); ++s) {
    const SimTK::MassProperties mp = actor.bodies[s].getBodyMassProperties(state);
    const Inertia central = mp.calcCentralInertia();
    const auto& I = actor.description.segments[s].massProperties.inertiaAboutCom;
    EXPECT_NEAR(central.getMoments()[0], I[0], 1e-9) << actor.description.segments[s].name;
    EXPECT_NEAR(central.getMoments()[2], I[8], 1e-9) << actor.description.segments[s].name;
    EXPECT_NEAR(central.getProducts()[0], I[1], 1e-9) << actor.description.segments[s].name;
  }
}

TEST_P(HumanSystem, InitialStateHasTheFeetOnTheGround) {
  Built built(GetParam());
  ActorModel& actor = built.actor();
  State state = built.system->makeInitialState();
  double lowest = Infinity;
  double lowestNonFoot = Infinity;
  std::map<int, double> lowestPerFoot;
  for (const ContactHandle& contact : actor.contacts) {
    const double z = actor.bodies[contact.segment].findStationLocationInGround(state, contact.centerInBody)[2] - contact.radius;
    lowest = std::min(lowest, z);
    const bool isFoot = std::count(actor.footSegments.begin(), actor.footSegments.end(), contact.segment) > 0;
    if (!isFoot) lowestNonFoot = std::min(lowestNonFoot, z);
    const std::string& segment = actor.description.segments[contact.segment].name;
    if (segment == "foot_l" || segment == "foot_r") {
      auto [it, inserted] = lowestPerFoot.emplace(contact.segment, z);
      if (!inserted) it->second = std::min(it->second, z);
      // Heel and ball spheres both carry weight: the foot is flat within 3 mm.
      if (contact.name.find("heel") != std::string::npos || contact.name.find("ball") != std::string::npos) {
        EXPECT_LT(z, 0.003) << contact.name;
      }
    }
  }
  // Pressed a few mm into the compliant ground, as far as the body's weight presses it.
  EXPECT_LT(lowest, 0.0);
  EXPECT_GT(lowest, -0.01);
  ASSERT_EQ(lowestPerFoot.size(), 2u);
  for (const auto& [segment, z] : lowestPerFoot) EXPECT_NEAR(z, lowest, 1e-3) << actor.description.segments[segment].name;
  EXPECT_GT(lowestNonFoot, 0.3);  // hands, knees, buttocks well clear of the ground
  // Upright: the pelvis at about its reference height, over the shot's start position.
  const Vec3 pelvis = actor.bodies[0].getBodyOriginLocation(state);
  EXPECT_NEAR(pelvis[2], actor.bodyOriginInModel[0][2], 0.02);
  EXPECT_NEAR(pelvis[0], 0.0, 0.03);
  EXPECT_NEAR(pelvis[1], 0.0, 1e-9);
}

TEST_P(HumanSystem, InitialStateFollowsStartPositionAndHeading) {
  Built built(GetParam());
  built.shot.actors[0].startPosition = {1.5, -2.0, 0};
  built.shot.actors[0].startHeadingRad = M_PI / 2;  // faces +Y
  built.system = std::make_unique<ShotSystem>(built.shot, sourceDir());
  State state = built.system->makeInitialState();
  const Vec3 pelvis = built.origin(state, "pelvis");
  EXPECT_NEAR(pelvis[0], 1.5, 0.03);
  EXPECT_NEAR(pelvis[1], -2.0, 0.03);
  // Facing +Y, the left foot is at −X of the right one.
  EXPECT_LT(built.origin(state, "foot_l")[0], built.origin(state, "foot_r")[0] - 0.1);
  // The toes point +Y: the toe-tip sphere is ahead (+y) of the ankle.
  const ContactSphere* toe = nullptr;
  for (const ContactSphere& sphere : built.actor().description.contacts)
    if (sphere.name == (GetParam() == "man" ? "toes_l_toe_tip" : "foot_l_toe_tip")) toe = &sphere;
  ASSERT_NE(toe, nullptr);
  const std::string toeSegment = built.actor().description.segments[toe->segment].name;
  const Vec3 tip = built.station(state, toeSegment, Vec3(toe->center[0], toe->center[1], toe->center[2]));
  EXPECT_GT(tip[1] - built.origin(state, "foot_l")[1], 0.1);
}

// docs/models.md "DOF conventions", on the Simbody model: one angle set, the rest at zero.
TEST_P(HumanSystem, SignConventions) {
  Built built(GetParam());
  const State reference = built.referenceState();
  const auto moved = [&](const std::string& dof, double angle, const std::string& body) {
    State state = reference;
    built.setDof(state, dof, angle);
    return built.origin(state, body) - built.origin(reference, body);
  };
  // Knee flexion (> 0) swings the foot backward (−x) and up, relative to the hip.
  {
    State state = reference;
    built.setDof(state, "knee_l_pitch", 0.5);
    const Vec3 footFromHip = built.origin(state, "foot_l") - built.origin(state, "thigh_l");
    EXPECT_LT(footFromHip[0], -0.1) << footFromHip;
    const Vec3 d = moved("knee_l_pitch", 0.5, "foot_l");
    EXPECT_LT(d[0], -0.1);
    EXPECT_GT(d[2], 0.02);
    EXPECT_NEAR(d[1], 0, 1e-9);
    EXPECT_LT(moved("knee_l_pitch", 0.5, "foot_r").norm(), 1e-12);  // the other leg stays
  }
  // Hip flexion (< 0) swings the knee forward.
  EXPECT_GT(moved("hip_l_pitch", -0.6, "shank_l")[0], 0.15);
  // Left hip roll > 0: abduction, the foot moves to the left (+y) and up.
  {
    const Vec3 d = moved("hip_l_roll", 0.4, "foot_l");
    EXPECT_GT(d[1], 0.1);
    EXPECT_GT(d[2], 0.02);
  }
  // The right side is the mirror: right hip roll < 0 abducts (−y).
  EXPECT_LT(moved("hip_r_roll", -0.4, "foot_r")[1], -0.1);
  // Shoulder pitch < 0 raises the arm forward: the hand moves forward and up.
  {
    const Vec3 d = moved("shoulder_l_pitch", -M_PI / 2, "hand_l");
    EXPECT_GT(d[0], 0.4);
    EXPECT_GT(d[2], 0.4);
    const Vec3 overhead = moved("shoulder_l_pitch", -M_PI, "hand_l");
    EXPECT_GT(overhead[2], 1.0);  // −180° = overhead
    EXPECT_NEAR(overhead[0], 0, 0.05);
  }
  // Left shoulder roll > 0: the arm abducts to the left.
  EXPECT_GT(moved("shoulder_l_roll", M_PI / 2, "hand_l")[1], 0.3);
  // Elbow flexion (< 0) brings the hand forward and up.
  {
    const Vec3 d = moved("elbow_l_pitch", -M_PI / 2, "hand_l");
    EXPECT_GT(d[0], 0.15);
    EXPECT_GT(d[2], 0.15);
  }
  // Waist and neck pitch > 0 bend forward.
  EXPECT_GT(moved("waist_pitch", 0.5, "head")[0], 0.1);
  EXPECT_LT(moved("waist_pitch", 0.5, "head")[2], -0.02);
  // Ankle pitch > 0 (plantarflexion) lowers the toes.
  {
    State state = reference;
    const ContactSphere* toe = nullptr;
    for (const ContactSphere& sphere : built.actor().description.contacts)
      if (sphere.name == (GetParam() == "man" ? "toes_l_toe_tip" : "foot_l_toe_tip")) toe = &sphere;
    ASSERT_NE(toe, nullptr);
    const std::string toeSegment = built.actor().description.segments[toe->segment].name;
    const Vec3 center(toe->center[0], toe->center[1], toe->center[2]);
    const Vec3 before = built.station(reference, toeSegment, center);
    built.setDof(state, "ankle_l_pitch", 0.4);
    const Vec3 after = built.station(state, toeSegment, center);
    EXPECT_LT(after[2] - before[2], -0.03) << before << " -> " << after;
    // and the heel rises
    const Vec3 heel(-0.03, toe->center[1], 0.02);
    EXPECT_GT(built.station(state, "foot_l", heel)[2] - built.station(reference, "foot_l", heel)[2], 0.005);
  }
  if (GetParam() == "man") { EXPECT_LT(moved("toe_l_pitch", 0.5, "toes_l").norm(), 1e-12); }  // rotates about its own origin
}

TEST_P(HumanSystem, DisturbanceOnlyDuringItsWindow) {
  Built built(GetParam());
  built.shot = loadTestShot("push_stand.yaml");  // with its 60 N push at 1.0–1.2 s
  built.shot.actors[0].model = GetParam();
  built.system = std::make_unique<ShotSystem>(built.shot, sourceDir());
  const ActorModel& actor = built.actor();
  EXPECT_EQ(built.system->disturbanceForce(actor, 0.99)[0], 0.0);
  EXPECT_EQ(built.system->disturbanceForce(actor, 1.0)[0], 60.0);
  EXPECT_EQ(built.system->disturbanceForce(actor, 1.1)[0], 60.0);
  EXPECT_EQ(built.system->disturbanceForce(actor, 1.2)[0], 0.0);  // the end is exclusive
  EXPECT_EQ(built.system->disturbanceForce(actor, 1.1)[2], 0.0);
}

// At rest on the ground, before anything moves, the ground carries about the body weight.
TEST_P(HumanSystem, ContactForcesAtRestCarryTheWeightThroughTheFeet) {
  Built built(GetParam());
  ActorModel& actor = built.actor();
  State state = built.system->makeInitialState();
  built.system->system().realize(state, Stage::Dynamics);
  std::vector<Vec3> forces;
  built.system->contactForces(state, actor, forces);
  ASSERT_EQ(forces.size(), actor.contacts.size());
  // The start pose is pressed into the ground until the contacts carry the body's weight, and
  // only the feet touch; every contact pushes up.
  Vec3 total(0);
  for (std::size_t c = 0; c < forces.size(); ++c) {
    total += forces[c];
    const bool isFoot = std::count(actor.footSegments.begin(), actor.footSegments.end(), actor.contacts[c].segment) > 0;
    if (!isFoot) { EXPECT_EQ(forces[c].norm(), 0.0) << actor.contacts[c].name; }
    EXPECT_GE(forces[c][2], 0.0) << actor.contacts[c].name;
  }
  const double weight = actor.mass * 9.80665;
  EXPECT_NEAR(total[2], weight, 1e-3 * weight) << total;
  EXPECT_LT(std::hypot(total[0], total[1]), 0.01 * weight) << total;
}

// start.speed: the runner's estimated initial conditions. The centre of mass moves at the start
// speed along the heading, the whole body has no angular momentum, and the planted (loaded)
// foot spheres are at rest: the start neither slides the foot nor pitches the body.
TEST(HumanSystemStart, RunnerStartsAtSpeedWithThePlantedFootAtRestAndNoAngularMomentum) {
  const Shot shot = run_testing::straightRunShot("start_state", 4.0, 0.1, true);
  ShotSystem system(shot, sourceDir());
  const State state = system.makeInitialState();
  system.system().realize(state, Stage::Dynamics);
  const ActorModel& actor = system.actors()[0];
  const CenterOfMass com = actorCenterOfMass(system.matter(), actor, state);
  EXPECT_NEAR(com.velocity[0], 4.0, 1e-9);
  EXPECT_NEAR(com.velocity[1], 0.0, 1e-9);
  EXPECT_NEAR(com.velocity[2], 0.0, 1e-9);
  EXPECT_LT(actorAngularMomentum(system.matter(), actor, state).norm(), 1e-8);
  std::vector<Vec3> forces;
  system.contactForces(state, actor, forces);
  int planted = 0;
  for (std::size_t c = 0; c < actor.contacts.size(); ++c) {
    if (forces[c][2] <= 1.0) continue;
    ++planted;
    const ContactHandle& contact = actor.contacts[c];
    const Vec3 v = system.matter().getMobilizedBody(contact.body).findStationVelocityInGround(state, contact.centerInBody);
    EXPECT_LT(v.norm(), 1e-8) << contact.name;
  }
  EXPECT_GE(planted, 2);  // mid-stance on a flat foot: heel and ball
}

INSTANTIATE_TEST_SUITE_P(Models, HumanSystem, ::testing::Values("woman", "man"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace athletics::sim
