#include "controller/body_state.hpp"

#include <algorithm>
#include <cmath>

namespace athletics::sim {

using namespace SimTK;

namespace {

// One body's state-cache entries, looked up once. Every MobilizedBody accessor finds its cache
// entry afresh (a dynamic_cast and a stage check), and the whole-body sums below run inside
// every force evaluation (the run controller's command()): written with the convenience
// accessors they made 27 lookups per body per call, ~11 % of the running benchmark's time.
// The arithmetic is that of Simbody's inline operators (findStationLocationInGround,
// findStationVelocityInGround, calcBodyMomentumAboutBodyMassCenterInGround), in the same order,
// so the results are the same to the bit.
struct BodyCache {
  const SimTK::MassProperties& mass;
  const Transform& X_GB;
};

BodyCache bodyCache(const MobilizedBody& body, const State& state) {
  return {body.getBodyMassProperties(state), body.getBodyTransform(state)};
}

Vec3 comPosition(const ActorModel& actor, const State& state) {
  Vec3 position(0);
  double mass = 0;
  for (const MobilizedBody& body : actor.bodies) {
    const BodyCache b = bodyCache(body, state);
    const double m = b.mass.getMass();
    position += m * (b.X_GB * b.mass.getMassCenter());
    mass += m;
  }
  position /= mass;
  return position;
}

// v + w × (R s): findStationVelocityInGround for station s of a body with spatial velocity V_GB.
Vec3 stationVelocity(const Transform& X_GB, const SpatialVec& V_GB, const Vec3& station) {
  const Vec3 r = X_GB.R() * station;
  return V_GB[1] + V_GB[0] % r;
}

// Angular momentum about comPosition, and (if wanted) the inertia about it, both world axes.
Vec3 momentumAbout(const ActorModel& actor, const State& state, const Vec3& com, Mat33* inertia) {
  Vec3 momentum(0);
  for (const MobilizedBody& body : actor.bodies) {
    const BodyCache b = bodyCache(body, state);
    const SpatialVec& V_GB = body.getBodyVelocity(state);
    // The body's central inertia in world axes; its momentum about its own mass centre
    // (angular, linear), shifted to the actor's.
    const Inertia I_Bc_G = b.mass.calcCentralInertia().reexpress(~b.X_GB.R());
    const Vec3 angular = I_Bc_G * V_GB[0];
    const Vec3 linear = b.mass.getMass() * stationVelocity(b.X_GB, V_GB, b.mass.getMassCenter());
    const Vec3 bodyCom = b.X_GB * b.mass.getMassCenter();
    momentum += angular + cross(bodyCom - com, linear);
    if (inertia) {
      const Vec3 r = bodyCom - com;
      *inertia += I_Bc_G.toMat33() + b.mass.getMass() * (dot(r, r) * Mat33(1) - r * ~r);
    }
  }
  return momentum;
}

}  // namespace

CenterOfMass actorCenterOfMass(const SimbodyMatterSubsystem&, const ActorModel& actor, const State& state) {
  CenterOfMass com{Vec3(0), Vec3(0)};
  double mass = 0;
  for (const MobilizedBody& body : actor.bodies) {
    const BodyCache b = bodyCache(body, state);
    const double m = b.mass.getMass();
    com.position += m * (b.X_GB * b.mass.getMassCenter());
    com.velocity += m * stationVelocity(b.X_GB, body.getBodyVelocity(state), b.mass.getMassCenter());
    mass += m;
  }
  com.position /= mass;
  com.velocity /= mass;
  return com;
}

Vec3 actorCenterOfMassAcceleration(const SimbodyMatterSubsystem&, const ActorModel& actor, const State& state) {
  Vec3 acceleration(0);
  double mass = 0;
  for (const MobilizedBody& body : actor.bodies) {
    const double m = body.getBodyMass(state);
    acceleration += m * body.findStationAccelerationInGround(state, body.getBodyMassCenterStation(state));
    mass += m;
  }
  return acceleration / mass;
}

Vec3 actorAngularMomentum(const SimbodyMatterSubsystem&, const ActorModel& actor, const State& state) {
  return momentumAbout(actor, state, comPosition(actor, state), nullptr);
}

Vec3 actorAverageAngularVelocity(const SimbodyMatterSubsystem&, const ActorModel& actor, const State& state) {
  Mat33 inertia(0);
  const Vec3 momentum = momentumAbout(actor, state, comPosition(actor, state), &inertia);
  return inertia.invert() * momentum;
}

double SupportPolygon::signedDistance(const Vec2& p) const {
  if (vertices.empty()) return -Infinity;
  if (vertices.size() == 1) return -(p - vertices[0]).norm();
  double inside = Infinity;   // distance to the nearest edge line, if inside all of them
  double outside = Infinity;  // distance to the nearest edge segment
  bool isInside = vertices.size() >= 3;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[(i + 1) % vertices.size()];
    const Vec2 edge = b - a;
    const double length = edge.norm();
    if (length < 1e-12) continue;
    const double side = (edge[0] * (p[1] - a[1]) - edge[1] * (p[0] - a[0])) / length;  // > 0: left = inside
    if (side < 0) isInside = false;
    inside = std::min(inside, side);
    const double t = std::clamp(dot(p - a, edge) / (length * length), 0.0, 1.0);
    outside = std::min(outside, (p - (a + t * edge)).norm());
  }
  return isInside ? inside : -outside;
}

SupportPolygon convexHull(std::vector<Vec2> points) {
  SupportPolygon polygon;
  if (points.empty()) return polygon;
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
  });
  // Repeated points would give zero-length hull edges (a single point twice is one point).
  points.erase(std::unique(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) { return a == b; }), points.end());
  const auto turn = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  // Andrew's monotone chain.
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(points.size() == 1 ? 1 : k - 1);
  polygon.vertices = hull;

  double area = 0;
  Vec2 centroid(0, 0);
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % hull.size()];
    const double cross2 = a[0] * b[1] - b[0] * a[1];
    area += cross2;
    centroid += (a + b) * cross2;
  }
  if (std::abs(area) > 1e-12) {
    polygon.centroid = centroid / (3 * area);
  } else {
    for (const Vec2& p : hull) polygon.centroid += p;
    polygon.centroid /= static_cast<double>(hull.size());
  }
  return polygon;
}

SupportPolygon supportPolygon(const SimbodyMatterSubsystem&, const ActorModel& actor, const State& state,
                              const std::vector<int>& segments, double tolerance) {
  std::vector<Vec2> points;
  for (const ContactHandle& contact : actor.contacts) {
    if (std::find(segments.begin(), segments.end(), contact.segment) == segments.end()) continue;
    const Vec3 center = actor.bodies[contact.segment].findStationLocationInGround(state, contact.centerInBody);
    if (center[2] - contact.radius <= tolerance) points.push_back(Vec2(center[0], center[1]));
  }
  return convexHull(points);
}

Vec3 bodyAttitude(const Rotation& R_HB) {
  const Mat33& R = R_HB.asMat33();
  return Vec3(std::atan2(R(0, 2), R(2, 2)), std::atan2(R(2, 1), R(2, 2)), std::atan2(R(1, 0), R(0, 0)));
}

TwoLinkSolution solveTwoLink(double upperLength, double lowerLength, double distance) {
  TwoLinkSolution solution;
  const double maxReach = upperLength + lowerLength;
  const double minReach = std::abs(upperLength - lowerLength);
  if (distance > maxReach || distance < minReach) solution.reachable = false;
  const double d = std::clamp(distance, minReach + 1e-9, maxReach - 1e-9);
  // Law of cosines for the interior angle at the middle joint and at the root.
  const double cosMiddle = (upperLength * upperLength + lowerLength * lowerLength - d * d) / (2 * upperLength * lowerLength);
  solution.middleFlexion = Pi - std::acos(std::clamp(cosMiddle, -1.0, 1.0));
  const double cosUpper = (upperLength * upperLength + d * d - lowerLength * lowerLength) / (2 * upperLength * d);
  solution.upperOffset = std::acos(std::clamp(cosUpper, -1.0, 1.0));
  return solution;
}

LegAngles legInverseKinematics(double thighLength, double shankLength, const Vec3& hipToAnkle, double thighYaw) {
  LegAngles angles;
  const TwoLinkSolution ik = solveTwoLink(thighLength, shankLength, hipToAnkle.norm());
  angles.knee = ik.middleFlexion;
  angles.reachable = ik.reachable;
  // The ankle in the thigh's frame after the roll: down the thigh, then down the shank bent
  // back by the knee in the plane the yaw turned.
  const double back = shankLength * std::sin(angles.knee);
  const Vec3 w(-back * std::cos(thighYaw), -back * std::sin(thighYaw), -thighLength - shankLength * std::cos(angles.knee));
  // hipToAnkle = R_y(pitch) R_x(roll) w. The y component fixes the roll:
  // w1 cos(roll) - w2 sin(roll) = v1, the branch through roll = 0 for v1 = w1.
  const Vec3 v = hipToAnkle * (w.norm() / hipToAnkle.norm());  // the reachable point along the line
  const double a = std::sqrt(w[1] * w[1] + w[2] * w[2]);
  angles.hipRoll = -std::acos(std::clamp(v[1] / a, -1.0, 1.0)) - std::atan2(w[2], w[1]);
  // Then the pitch turns (x, z) of the rolled w onto (v0, v2).
  const double x = w[0], z = w[1] * std::sin(angles.hipRoll) + w[2] * std::cos(angles.hipRoll);
  angles.hipPitch = std::atan2(v[0], v[2]) - std::atan2(x, z);
  angles.hipPitch = std::remainder(angles.hipPitch, 2 * Pi);
  return angles;
}

}  // namespace athletics::sim
