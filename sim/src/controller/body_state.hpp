// Whole-body quantities the controllers (and the cache) need: an actor's centre of mass, its
// momentum, its support polygon, and inverse kinematics of a two-link limb.
#pragma once

#include <Simbody.h>

#include <vector>

#include "model/human_system.hpp"

namespace athletics::sim {

struct CenterOfMass {
  SimTK::Vec3 position;  // m, world
  SimTK::Vec3 velocity;  // m/s, world
};

// Needs Stage::Velocity.
CenterOfMass actorCenterOfMass(const SimTK::SimbodyMatterSubsystem& matter, const ActorModel& actor,
                               const SimTK::State& state);
// Needs Stage::Acceleration. m/s², world.
SimTK::Vec3 actorCenterOfMassAcceleration(const SimTK::SimbodyMatterSubsystem& matter, const ActorModel& actor,
                                          const SimTK::State& state);
// Angular momentum about the actor's centre of mass, world axes, kg·m²/s. Needs Stage::Velocity.
SimTK::Vec3 actorAngularMomentum(const SimTK::SimbodyMatterSubsystem& matter, const ActorModel& actor,
                                 const SimTK::State& state);

// The whole body's average angular velocity, I⁻¹ L with I its inertia about the centre of mass
// (Orin and Goswami's centroidal dynamics): how fast the body as a whole pitches and rolls,
// which only the ground reaction's moment can change. World axes, rad/s. Needs Stage::Velocity.
SimTK::Vec3 actorAverageAngularVelocity(const SimTK::SimbodyMatterSubsystem& matter, const ActorModel& actor,
                                        const SimTK::State& state);

// Convex hull (counter-clockwise, seen from above) of ground points.
struct SupportPolygon {
  std::vector<SimTK::Vec2> vertices;
  SimTK::Vec2 centroid{0, 0};   // area centroid (mean of the points if degenerate)
  bool empty() const { return vertices.empty(); }
  // Signed distance from p to the boundary: positive inside, negative outside. m.
  double signedDistance(const SimTK::Vec2& p) const;
};
SupportPolygon convexHull(std::vector<SimTK::Vec2> points);

// The support polygon of the actor's spheres on the given segments that are within
// `tolerance` of the ground (z of the sphere's lowest point). Needs Stage::Position.
SupportPolygon supportPolygon(const SimTK::SimbodyMatterSubsystem& matter, const ActorModel& actor,
                              const SimTK::State& state, const std::vector<int>& segments, double tolerance);

// Pitch (about the frame H's y), roll (about x) and yaw (about z) of a body whose orientation in
// H is R_HB (H: the heading frame, Z up), rad. Pitch and roll are exact for a body tilted about
// one axis and good for small combined tilts.
SimTK::Vec3 bodyAttitude(const SimTK::Rotation& R_HB);

// Planar two-link inverse kinematics (hip–knee–ankle, shoulder–elbow–wrist): the interior
// flexion of the middle joint and the angle of the upper link from the line to the target,
// for a target at `distance` (clamped to what the limb can reach). rad.
struct TwoLinkSolution {
  double middleFlexion = 0;      // 0 = straight
  double upperOffset = 0;        // angle between the upper link and the root→target line
  bool reachable = true;
};
TwoLinkSolution solveTwoLink(double upperLength, double lowerLength, double distance);

// A leg's hip pitch and roll and knee flexion that put the ankle at hipToAnkle (m, pelvis frame)
// from the hip, exactly, for a hip that pitches (about y), then rolls (x), then turns the thigh
// by thighYaw about its own long axis (+z; the knee's bend plane turns with it), and a knee
// that bends about the thigh's y. rad, the model's signs: hip flexion negative, knee flexion
// positive, roll positive towards +y. (With the knee bent, the yaw moves the ankle sideways:
// on a planted foot it is fixed by the foot's heading, so it is an input here.)
struct LegAngles { double hipPitch = 0, hipRoll = 0, knee = 0; bool reachable = true; };
LegAngles legInverseKinematics(double thighLength, double shankLength, const SimTK::Vec3& hipToAnkle, double thighYaw);

}  // namespace athletics::sim
