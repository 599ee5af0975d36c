// sim/src/controller/body_state.cpp (support polygons, two-link IK) and the header-only
// controller pieces beside it: trajectory.hpp (SmoothTransition), state_machine.hpp.
#include "controller/body_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controller/state_machine.hpp"
#include "controller/trajectory.hpp"

namespace athletics::sim {
namespace {

using SimTK::Vec2;

double signedArea(const std::vector<Vec2>& polygon) {
  double area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    area += a[0] * b[1] - b[0] * a[1];
  }
  return area / 2;
}

bool hasVertex(const SupportPolygon& polygon, const Vec2& p) {
  for (const Vec2& v : polygon.vertices)
    if ((v - p).norm() < 1e-12) return true;
  return false;
}

// A 0.2 x 0.1 m rectangle (a pair of feet, roughly) with points inside and on its edges.
std::vector<Vec2> rectangleWithInteriorPoints() {
  return {Vec2(0, 0), Vec2(0.2, 0), Vec2(0.2, 0.1), Vec2(0, 0.1), Vec2(0.1, 0.05), Vec2(0.05, 0.02), Vec2(0.1, 0), Vec2(0.2, 0.05)};
}

TEST(ConvexHull, RectangleIsCounterClockwiseWithoutInteriorOrEdgePoints) {
  const SupportPolygon polygon = convexHull(rectangleWithInteriorPoints());
  ASSERT_EQ(polygon.vertices.size(), 4u);
  for (const Vec2& corner : {Vec2(0, 0), Vec2(0.2, 0), Vec2(0.2, 0.1), Vec2(0, 0.1)}) EXPECT_TRUE(hasVertex(polygon, corner)) << corner;
  EXPECT_NEAR(signedArea(polygon.vertices), 0.02, 1e-12);  // > 0: counter-clockwise seen from above
  EXPECT_NEAR(polygon.centroid[0], 0.1, 1e-12);
  EXPECT_NEAR(polygon.centroid[1], 0.05, 1e-12);
  EXPECT_FALSE(polygon.empty());
}

TEST(ConvexHull, AreaCentroidIsNotTheVertexMean) {
  // A right triangle with many points near one corner: the hull's area centroid is (1/3, 1/3).
  const SupportPolygon polygon = convexHull({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0.01, 0.01), Vec2(0.02, 0.01)});
  ASSERT_EQ(polygon.vertices.size(), 3u);
  EXPECT_NEAR(polygon.centroid[0], 1.0 / 3, 1e-12);
  EXPECT_NEAR(polygon.centroid[1], 1.0 / 3, 1e-12);
}

TEST(ConvexHull, Empty) {
  const SupportPolygon polygon = convexHull({});
  EXPECT_TRUE(polygon.empty());
  EXPECT_EQ(polygon.signedDistance(Vec2(0, 0)), -SimTK::Infinity);
}

TEST(ConvexHull, CollinearPointsGiveTheEndPoints) {
  const SupportPolygon polygon = convexHull({Vec2(0.3, 0.3), Vec2(0, 0), Vec2(0.1, 0.1), Vec2(0.2, 0.2)});
  ASSERT_EQ(polygon.vertices.size(), 2u);
  EXPECT_TRUE(hasVertex(polygon, Vec2(0, 0)));
  EXPECT_TRUE(hasVertex(polygon, Vec2(0.3, 0.3)));
  EXPECT_NEAR(polygon.centroid[0], 0.15, 1e-12);
  EXPECT_NEAR(polygon.centroid[1], 0.15, 1e-12);
  // A segment has no inside: on it the distance is 0, beside it negative.
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.1, 0.1)), 0.0, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.2, 0.0)), -0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(-0.3, -0.4)), -0.5, 1e-12);  // beyond an end: to the end point
}

TEST(ConvexHull, SinglePoint) {
  const SupportPolygon polygon = convexHull({Vec2(0.1, -0.2)});
  ASSERT_EQ(polygon.vertices.size(), 1u);
  EXPECT_NEAR(polygon.centroid[0], 0.1, 1e-12);
  EXPECT_NEAR(polygon.centroid[1], -0.2, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.4, 0.2)), -0.5, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.1, -0.2)), 0.0, 1e-12);
}

TEST(ConvexHull, DuplicatePointsAreMerged) {
  std::vector<Vec2> points = rectangleWithInteriorPoints();
  const std::vector<Vec2> copy = points;
  points.insert(points.end(), copy.begin(), copy.end());
  points.push_back(Vec2(0.2, 0.1));
  const SupportPolygon polygon = convexHull(points);
  ASSERT_EQ(polygon.vertices.size(), 4u);
  EXPECT_NEAR(signedArea(polygon.vertices), 0.02, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.1, 0.05)), 0.05, 1e-12);
}

TEST(ConvexHull, OnePointGivenTwiceIsOnePoint) {
  // E.g. one sphere's contact reported twice. A degenerate hull must still measure distance.
  const SupportPolygon polygon = convexHull({Vec2(0.1, 0.1), Vec2(0.1, 0.1)});
  EXPECT_EQ(polygon.vertices.size(), 1u);
  EXPECT_NEAR(polygon.centroid[0], 0.1, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.4, 0.5)), -0.5, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.1, 0.1)), 0.0, 1e-12);
}

TEST(SupportPolygon, SignedDistanceInsideAndOutside) {
  const SupportPolygon polygon = convexHull(rectangleWithInteriorPoints());
  // Inside: positive, the distance to the nearest edge.
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.1, 0.05)), 0.05, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.18, 0.05)), 0.02, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.05, 0.01)), 0.01, 1e-12);
  // On an edge: 0.
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.1, 0.0)), 0.0, 1e-12);
  // Outside beside an edge: minus the distance to it; beyond a corner: to the corner.
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.1, -0.03)), -0.03, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.25, 0.05)), -0.05, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(0.23, 0.14)), -0.05, 1e-12);  // 3-4-5 from (0.2, 0.1)
  EXPECT_NEAR(polygon.signedDistance(Vec2(-0.03, -0.04)), -0.05, 1e-12);
}

TEST(SupportPolygon, SignedDistanceOfATriangleInterior) {
  const SupportPolygon polygon = convexHull({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)});
  // The incentre of the 1-1-√2 right triangle is at r = (2 − √2)/2 from every edge.
  const double r = (2 - std::sqrt(2.0)) / 2;
  EXPECT_NEAR(polygon.signedDistance(Vec2(r, r)), r, 1e-12);
  EXPECT_NEAR(polygon.signedDistance(Vec2(1, 1)), -std::sqrt(0.5), 1e-12);  // beyond the hypotenuse
}

// Law of cosines: d² = a² + b² − 2ab cos(π − flexion), b² = a² + d² − 2ad cos(offset).
TEST(SolveTwoLink, MatchesTheLawOfCosines) {
  const double a = 0.42, b = 0.40;
  for (double d : {0.1, 0.3, 0.55, 0.7, 0.8}) {
    const TwoLinkSolution s = solveTwoLink(a, b, d);
    EXPECT_TRUE(s.reachable) << d;
    const double interior = M_PI - s.middleFlexion;
    EXPECT_NEAR(d * d, a * a + b * b - 2 * a * b * std::cos(interior), 1e-12) << d;
    EXPECT_NEAR(b * b, a * a + d * d - 2 * a * d * std::cos(s.upperOffset), 1e-12) << d;
    EXPECT_GT(s.middleFlexion, 0);
    EXPECT_LT(s.middleFlexion, M_PI);
    // Forward kinematics: the upper link at +offset from the root→target line, the lower one
    // bent back by the flexion, end exactly at the target.
    const Vec2 middle(a * std::cos(s.upperOffset), a * std::sin(s.upperOffset));
    const Vec2 end = middle + Vec2(b * std::cos(s.upperOffset - s.middleFlexion), b * std::sin(s.upperOffset - s.middleFlexion));
    EXPECT_NEAR(end[0], d, 1e-9) << d;
    EXPECT_NEAR(end[1], 0, 1e-9) << d;
  }
  // A right angle at the middle joint: d = √(a² + b²).
  EXPECT_NEAR(solveTwoLink(0.3, 0.4, 0.5).middleFlexion, M_PI / 2, 1e-12);
  EXPECT_NEAR(solveTwoLink(0.3, 0.4, 0.5).upperOffset, std::atan2(0.4, 0.3), 1e-12);
}

TEST(SolveTwoLink, FullExtensionIsStraight) {
  const TwoLinkSolution s = solveTwoLink(0.42, 0.40, 0.82);
  EXPECT_TRUE(s.reachable);
  EXPECT_NEAR(s.middleFlexion, 0.0, 1e-3);
  EXPECT_NEAR(s.upperOffset, 0.0, 1e-3);
  EXPECT_TRUE(std::isfinite(s.middleFlexion));
}

TEST(SolveTwoLink, OutOfReachIsClampedAndFlagged) {
  const TwoLinkSolution far = solveTwoLink(0.42, 0.40, 1.5);
  EXPECT_FALSE(far.reachable);
  EXPECT_NEAR(far.middleFlexion, 0.0, 1e-3);
  EXPECT_NEAR(far.upperOffset, 0.0, 1e-3);
  const TwoLinkSolution near = solveTwoLink(0.42, 0.40, 0.0);
  EXPECT_FALSE(near.reachable);
  EXPECT_NEAR(near.middleFlexion, M_PI, 1e-3);  // folded completely
  EXPECT_TRUE(std::isfinite(near.upperOffset));
}

TEST(SmoothTransition, EndpointsAndOutside) {
  const SmoothTransition blend{1.0, 2.0, 0.3, -0.5};
  EXPECT_DOUBLE_EQ(blend.value(1.0), 0.3);
  EXPECT_DOUBLE_EQ(blend.value(3.0), -0.5);
  EXPECT_DOUBLE_EQ(blend.value(0.0), 0.3);
  EXPECT_DOUBLE_EQ(blend.value(10.0), -0.5);
  EXPECT_NEAR(blend.value(2.0), -0.1, 1e-12);  // symmetric: halfway in time is halfway in value
  EXPECT_DOUBLE_EQ(blend.progress(0.5), 0.0);
  EXPECT_DOUBLE_EQ(blend.progress(2.0), 0.5);
  EXPECT_DOUBLE_EQ(blend.progress(4.0), 1.0);
  EXPECT_EQ(blend.rate(0.5), 0.0);
  EXPECT_EQ(blend.rate(1.0), 0.0);
  EXPECT_EQ(blend.rate(3.0), 0.0);
  EXPECT_EQ(blend.rate(3.5), 0.0);
}

TEST(SmoothTransition, MonotoneAndRateIsTheDerivative) {
  const SmoothTransition blend{0.5, 1.2, -0.2, 1.1};
  const double h = 1e-6;
  double previous = blend.value(0.4);
  double peak = 0;
  for (double t = 0.4; t <= 1.8; t += 0.01) {
    const double v = blend.value(t);
    EXPECT_GE(v, previous - 1e-15) << t;
    previous = v;
    const double numerical = (blend.value(t + h) - blend.value(t - h)) / (2 * h);
    EXPECT_NEAR(blend.rate(t), numerical, 1e-6) << t;
    peak = std::max(peak, blend.rate(t));
  }
  // The quintic's peak rate is 15/8 of the mean rate.
  EXPECT_NEAR(peak, 15.0 / 8 * (1.1 + 0.2) / 1.2, 1e-3);
  // Zero velocity at both ends (continuous torques when a ramp starts and stops).
  EXPECT_NEAR(blend.rate(0.5 + 1e-4), 0.0, 1e-6);
  EXPECT_NEAR(blend.rate(1.7 - 1e-4), 0.0, 1e-6);
}

TEST(SmoothTransition, DecreasingBlendIsMonotone) {
  const SmoothTransition blend{0.0, 0.5, 2.0, 1.0};
  for (double t = 0.0; t < 0.5; t += 0.005) {
    EXPECT_GE(blend.value(t), blend.value(t + 0.005));
    EXPECT_LE(blend.rate(t), 0.0);
  }
}

TEST(SmoothTransition, ZeroDurationSteps) {
  const SmoothTransition blend{2.0, 0.0, 1.0, 3.0};
  EXPECT_DOUBLE_EQ(blend.value(1.999), 1.0);
  EXPECT_DOUBLE_EQ(blend.value(2.0), 3.0);
  EXPECT_EQ(blend.rate(2.0), 0.0);
}

TEST(StateMachine, RecordsEveryTransition) {
  StateMachine machine({"balance", "gesture", "recover"}, 0);
  EXPECT_EQ(machine.current(), 0);
  EXPECT_EQ(machine.currentName(), "balance");
  EXPECT_TRUE(machine.events().empty());
  machine.transition(1, 1.25);
  machine.transition(1, 1.5);  // to the current state: no event
  machine.transition(2, 2.0);
  machine.transition(0, 3.5);
  ASSERT_EQ(machine.events().size(), 3u);
  EXPECT_EQ(machine.events()[0].time, 1.25);
  EXPECT_EQ(machine.events()[0].from, "balance");
  EXPECT_EQ(machine.events()[0].to, "gesture");
  EXPECT_EQ(machine.events()[1].from, "gesture");
  EXPECT_EQ(machine.events()[1].to, "recover");
  EXPECT_EQ(machine.events()[2].time, 3.5);
  EXPECT_EQ(machine.events()[2].to, "balance");
  EXPECT_EQ(machine.currentName(), "balance");
  EXPECT_EQ(machine.enteredAt(), 3.5);
  EXPECT_DOUBLE_EQ(machine.timeInState(4.0), 0.5);
  EXPECT_EQ(machine.names().size(), 3u);
}

TEST(StateMachine, NoOpTransitionKeepsTheEntryTime) {
  StateMachine machine({"a", "b"}, 1);
  EXPECT_EQ(machine.currentName(), "b");
  machine.transition(0, 1.0);
  machine.transition(0, 2.0);
  EXPECT_EQ(machine.enteredAt(), 1.0);
  EXPECT_EQ(machine.events().size(), 1u);
}

// Forward kinematics of the leg as the model builds it (hip: pitch about y, then roll about x,
// then the thigh's yaw about its own z; knee about the thigh's y), then the inverse kinematics
// must give the same hip and knee angles back, for a yawed thigh as for a straight one.
TEST(LegInverseKinematics, RecoversTheAnglesOfItsForwardKinematics) {
  const double thigh = 0.43, shank = 0.44;
  for (double yaw : {0.0, 0.3, -0.6})
    for (double pitch : {-0.5, -0.1, 0.2})
      for (double roll : {-0.2, 0.0, 0.15})
        for (double knee : {0.1, 0.6, 1.2}) {
          const SimTK::Rotation hip = SimTK::Rotation(pitch, SimTK::YAxis) * SimTK::Rotation(roll, SimTK::XAxis) * SimTK::Rotation(yaw, SimTK::ZAxis);
          const SimTK::Vec3 ankle = hip * (SimTK::Vec3(0, 0, -thigh) + SimTK::Rotation(knee, SimTK::YAxis) * SimTK::Vec3(0, 0, -shank));
          const LegAngles angles = legInverseKinematics(thigh, shank, ankle, yaw);
          EXPECT_TRUE(angles.reachable);
          EXPECT_NEAR(angles.hipPitch, pitch, 1e-9) << yaw << " " << pitch << " " << roll << " " << knee;
          EXPECT_NEAR(angles.hipRoll, roll, 1e-9) << yaw << " " << pitch << " " << roll << " " << knee;
          EXPECT_NEAR(angles.knee, knee, 1e-9) << yaw << " " << pitch << " " << roll << " " << knee;
        }
  // Out of reach: the leg points straight at the target.
  const LegAngles far = legInverseKinematics(thigh, shank, SimTK::Vec3(0, 0, -2), 0);
  EXPECT_FALSE(far.reachable);
  EXPECT_NEAR(far.hipPitch, 0, 1e-4);
  EXPECT_NEAR(far.knee, 0, 1e-4);
}

}  // namespace
}  // namespace athletics::sim
