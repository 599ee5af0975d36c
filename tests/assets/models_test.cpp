// Checks of the committed human models (assets/models/{man,woman}) made by
// assets/generator/make_human: meshes, masses against de Leva, joints, DOFs and contacts.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "athletics/mesh.hpp"

namespace athletics {
namespace {

using Vec3 = std::array<double, 3>;
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

struct Segment {
  std::string name, parent;
  double density = 0;
  TriangleMesh mesh;
  MassProperties props;
  Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  YAML::Node joint;
  bool hasJoint = false;
};

struct Model {
  YAML::Node yaml;
  std::vector<Segment> segments;
  std::map<std::string, int> index;
  const Segment& at(const std::string& name) const { return segments.at(index.at(name)); }
};

Model load(const std::string& name) {
  const std::string dir = std::string(ATHLETICS_SOURCE_DIR) + "/assets/models/" + name + "/";
  Model m;
  m.yaml = YAML::LoadFile(dir + "model.yaml");
  for (const auto& s : m.yaml["segments"]) {
    Segment seg;
    seg.name = s["name"].as<std::string>();
    seg.parent = s["parent"].as<std::string>();
    seg.density = s["density"].as<double>();
    seg.mesh = loadTriangleMesh(dir + s["mesh"].as<std::string>());
    seg.props = computeMassProperties(seg.mesh, seg.density);
    for (const auto& v : seg.mesh.vertices)
      for (int i = 0; i < 3; ++i) {
        seg.lo[i] = std::min(seg.lo[i], v[i]);
        seg.hi[i] = std::max(seg.hi[i], v[i]);
      }
    if (s["joint"]) {
      seg.joint.reset(s["joint"]);
      seg.hasJoint = true;
    }
    m.index[seg.name] = int(m.segments.size());
    m.segments.push_back(seg);
  }
  return m;
}

const Model& model(const std::string& name) {
  static std::map<std::string, Model> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, load(name)).first;
  return it->second;
}

// Closest distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  auto point = [&](double v, double w) {
    return Vec3{a[0] + v * ab[0] + w * ac[0], a[1] + v * ab[1] + w * ac[1], a[2] + v * ab[2] + w * ac[2]};
  };
  auto dist = [&](const Vec3& q) { const Vec3 d = sub(p, q); return std::sqrt(dot(d, d)); };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return dist(a);
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist(point(d1 / (d1 - d3), 0));
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist(point(0, d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return dist(Vec3{b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])});
  }
  const double denom = 1 / (va + vb + vc);
  return dist(point(vb * denom, vc * denom));
}

double distanceToSurface(const TriangleMesh& m, const Vec3& p) {
  double best = 1e9;
  for (const auto& t : m.triangles)
    best = std::min(best, pointTriangleDistance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  return best;
}

// Ray-parity inside test along a direction no mesh feature is aligned with.
bool inside(const TriangleMesh& m, const Vec3& p) {
  const Vec3 dir{0.5773, 0.5774, 0.57735};
  int hits = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Vec3 e1 = sub(b, a), e2 = sub(c, a), h = cross(dir, e2);
    const double det = dot(e1, h);
    if (std::abs(det) < 1e-15) continue;
    const Vec3 s = sub(p, a);
    const double u = dot(s, h) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 q = cross(s, e1);
    const double v = dot(dir, q) / det;
    if (v < 0 || u + v > 1) continue;
    if (dot(e2, q) / det > 0) ++hits;
  }
  return hits % 2 == 1;
}

class Models : public ::testing::TestWithParam<std::string> {};

TEST_P(Models, MeshesAreClosedOrientedAndDetailed) {
  const Model& m = model(GetParam());
  const std::set<std::string> major{"pelvis", "torso", "head", "thigh_l", "thigh_r", "shank_l",
                                    "shank_r", "upper_arm_l", "upper_arm_r"};
  for (const auto& s : m.segments) {
    EXPECT_EQ(checkClosedAndOriented(s.mesh), "") << s.name;
    if (major.count(s.name)) { EXPECT_GE(s.mesh.triangles.size(), 2000u) << s.name; }
  }
}

TEST_P(Models, SegmentAndDofCounts) {
  const Model& m = model(GetParam());
  const bool man = GetParam() == "man";
  EXPECT_EQ(m.segments.size(), man ? 17u : 15u);
  int dofs = 0;
  std::set<std::string> names;
  for (size_t i = 0; i < m.segments.size(); ++i) {
    const auto& s = m.segments[i];
    if (i == 0) {
      EXPECT_EQ(s.parent, "");
      EXPECT_FALSE(s.hasJoint);
      continue;
    }
    ASSERT_TRUE(m.index.count(s.parent)) << s.name;
    EXPECT_LT(m.index.at(s.parent), int(i)) << "parents before children: " << s.name;
    const std::string joint = s.joint["name"].as<std::string>();
    std::vector<Vec3> axes;
    for (const auto& d : s.joint["dofs"]) {
      ++dofs;
      const std::string axis = d["axis"].as<std::string>();
      const double sign = axis[0] == '-' ? -1 : 1;
      const char c = axis.back();
      axes.push_back({c == 'x' ? sign : 0, c == 'y' ? sign : 0, c == 'z' ? sign : 0});
      const std::string suffix = c == 'x' ? "_roll" : c == 'y' ? "_pitch" : "_yaw";
      EXPECT_EQ(d["name"].as<std::string>(), joint + suffix);
      EXPECT_TRUE(names.insert(d["name"].as<std::string>()).second);
      EXPECT_LT(d["min"].as<double>(), d["max"].as<double>());
      EXPECT_GT(d["torque_limit"].as<double>(), 0);
      EXPECT_GT(d["kp"].as<double>(), 0);
      EXPECT_GT(d["kd"].as<double>(), 0);
    }
    if (axes.size() == 2) { EXPECT_EQ(dot(axes[0], axes[1]), 0) << joint; }
    if (axes.size() == 3) { EXPECT_EQ(cross(axes[0], axes[1]), axes[2]) << joint; }
  }
  EXPECT_EQ(dofs, 30);
}

TEST_P(Models, HeightMassAndDeLevaFractions) {
  const Model& m = model(GetParam());
  const bool man = GetParam() == "man";
  double height = 0, mass = 0;
  for (const auto& s : m.segments) {
    height = std::max(height, s.hi[2]);
    mass += s.props.mass;
  }
  if (man) {
    EXPECT_GE(height, 1.78);
    EXPECT_LE(height, 1.82);
    EXPECT_GE(mass, 70);
    EXPECT_LE(mass, 75);
  } else {
    EXPECT_GE(height, 1.55);
    EXPECT_LE(height, 1.62);
    EXPECT_GE(mass, 45);
    EXPECT_LE(mass, 55);
  }
  EXPECT_NEAR(m.yaml["mass"].as<double>(), mass, 0.01);
  EXPECT_NEAR(m.yaml["height"].as<double>(), height, 1e-4);
  // de Leva (1996), % of body mass (shared/reference/README.md).
  const std::map<std::string, std::pair<double, double>> deLeva{
      {"head", {6.94, 6.68}},  {"trunk", {43.46, 42.57}}, {"upper_arm", {2.71, 2.55}},
      {"forearm", {1.62, 1.38}}, {"hand", {0.61, 0.56}}, {"thigh", {14.16, 14.78}},
      {"shank", {4.33, 4.81}}, {"foot", {1.37, 1.29}}};
  auto massOf = [&](const std::string& n) { return m.index.count(n) ? m.at(n).props.mass : 0.0; };
  for (const auto& [group, fractions] : deLeva) {
    const double expected = (man ? fractions.first : fractions.second) / 100;
    std::vector<double> actual;
    if (group == "head") actual = {massOf("head")};
    else if (group == "trunk") actual = {massOf("pelvis") + massOf("torso")};
    else if (group == "foot") actual = {massOf("foot_l") + massOf("toes_l"), massOf("foot_r") + massOf("toes_r")};
    else actual = {massOf(group + "_l"), massOf(group + "_r")};
    for (double a : actual) EXPECT_NEAR(a / mass, expected, 0.25 * expected) << group;
  }
}

TEST_P(Models, FeetStandOnTheGround) {
  const Model& m = model(GetParam());
  double lowest = 1e9;
  for (const auto& s : m.segments) lowest = std::min(lowest, s.lo[2]);
  EXPECT_EQ(lowest, 0.0);
  EXPECT_EQ(m.at("foot_l").lo[2], 0.0);
  EXPECT_EQ(m.at("foot_r").lo[2], 0.0);
  // Feet apart, at about hip width.
  EXPECT_GT(m.at("foot_l").lo[1], 0.01);
  EXPECT_LT(m.at("foot_r").hi[1], -0.01);
}

TEST_P(Models, JointsLieInsideParentAndChildBounds) {
  const Model& m = model(GetParam());
  for (const auto& s : m.segments) {
    if (!s.hasJoint) continue;
    const auto p = s.joint["position"].as<std::vector<double>>();
    ASSERT_EQ(p.size(), 3u);
    for (const Segment* b : {&m.at(s.parent), &s})
      for (int i = 0; i < 3; ++i) {
        EXPECT_GE(p[i], b->lo[i] - 0.02) << s.joint["name"] << " vs " << b->name << " axis " << i;
        EXPECT_LE(p[i], b->hi[i] + 0.02) << s.joint["name"] << " vs " << b->name << " axis " << i;
      }
  }
}

TEST_P(Models, ContactSpheresLieOnTheirSegmentSurface) {
  const Model& m = model(GetParam());
  std::set<std::string> names;
  int sole = 0;
  for (const auto& c : m.yaml["contacts"]) {
    const std::string name = c["name"].as<std::string>();
    EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
    const std::string segment = c["segment"].as<std::string>();
    ASSERT_TRUE(m.index.count(segment)) << name;
    const auto p = c["position"].as<std::vector<double>>();
    const double r = c["radius"].as<double>();
    const double d = distanceToSurface(m.at(segment).mesh, {p[0], p[1], p[2]});
    EXPECT_NEAR(d, r, 0.01) << name;
    const bool onSole = segment.rfind("foot", 0) == 0 || segment.rfind("toes", 0) == 0;
    if (onSole) {
      ++sole;
      EXPECT_NEAR(p[2], r, 1e-4) << name << " must touch z = 0";
    }
  }
  EXPECT_EQ(sole, 10);
  for (const std::string side : {"l", "r"}) {
    for (const std::string n : {"heel_medial", "heel_lateral", "ball_medial", "ball_lateral"})
      EXPECT_TRUE(names.count("foot_" + side + "_" + n)) << n;
    EXPECT_TRUE(names.count("hand_" + side + "_palm"));
  }
  EXPECT_GE(names.size(), 10u + 2 + 2 + 2 + 2 + 2 + 1);
}

// In the reference pose the arms hang clear of the trunk and thighs (away from the shoulder,
// where segmented models overlap by design), and the thighs clear of each other.
TEST_P(Models, LimbsDoNotIntersectTheBody) {
  const Model& m = model(GetParam());
  // The inside test itself: the torso's centre of mass is inside it, a point beside it is not.
  ASSERT_TRUE(inside(m.at("torso").mesh, m.at("torso").props.centerOfMass));
  ASSERT_FALSE(inside(m.at("torso").mesh, {0, 1, 1.2}));
  for (const std::string side : {"l", "r"}) {
    const auto shoulder = m.at("upper_arm_" + side).joint["position"].as<std::vector<double>>();
    for (const std::string part : {"upper_arm_", "forearm_", "hand_"}) {
      const Segment& arm = m.at(part + side);
      int inside_count = 0;
      for (size_t k = 0; k < arm.mesh.vertices.size(); k += 3) {
        const Vec3& v = arm.mesh.vertices[k];
        if (shoulder[2] - v[2] < 0.12) continue;
        for (const std::string body : {"torso", "pelvis", "thigh_l", "thigh_r"}) {
          const Segment& b = m.at(body);
          bool inBox = true;
          for (int i = 0; i < 3; ++i) inBox = inBox && v[i] >= b.lo[i] && v[i] <= b.hi[i];
          if (inBox && inside(b.mesh, v)) ++inside_count;
        }
      }
      EXPECT_EQ(inside_count, 0) << part << side;
    }
  }
  EXPECT_GT(m.at("thigh_l").lo[1], 0.0);
  EXPECT_LT(m.at("thigh_r").hi[1], 0.0);
}

INSTANTIATE_TEST_SUITE_P(models, Models, ::testing::Values("man", "woman"));

}  // namespace
}  // namespace athletics
