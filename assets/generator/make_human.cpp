// make_human: generates the segmented polygonal human models (assets/models/NAME/) from
// anthropometric parameters (assets/generator/human_params.yaml).
//
//   make_human assets/generator/human_params.yaml assets/models
//
// For each model: one closed, outward-oriented OBJ per body segment in the model frame
// (Z up, X forward, Y left, origin on the ground between the ankles, standing reference pose)
// and model.yaml with segments, joints, DOFs with limits and PD gains, and contact spheres.
// Segment cross-sections are scaled so that mesh volume x Dempster density gives de Leva's
// mass fraction of the target body mass. Gains follow the documented procedure
// (docs/models.md): kp = I_eff w^2, kd = 2 zeta sqrt(kp I_eff).
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <functional>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "athletics/errors.hpp"
#include "athletics/mesh.hpp"
#include "loft.hpp"

namespace athletics::generator {
namespace {

std::string gParamsPath;

[[noreturn]] void bad(const YAML::Node& node, const std::string& key, const std::string& what) {
  const YAML::Mark mark = node.Mark();
  throw InputError(SourceLocation{gParamsPath, mark.line + 1, mark.column + 1}, key, what);
}

YAML::Node need(const YAML::Node& node, const std::string& key, const std::string& path) {
  if (!node.IsMap()) bad(node, path, "expected a mapping");
  const YAML::Node child = node[key];
  if (!child) bad(node, path + "." + key, "missing");
  return child;
}

double num(const YAML::Node& node, const std::string& path) {
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    bad(node, path, "expected a number");
  }
}

std::vector<double> nums(const YAML::Node& node, const std::string& path, size_t count) {
  if (!node.IsSequence() || (count && node.size() != count))
    bad(node, path, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < node.size(); ++i) out.push_back(num(node[i], path));
  return out;
}

Shape parseShape(const YAML::Node& node, const std::string& path) {
  Shape shape;
  const auto caps = nums(need(node, "caps", path), path + ".caps", 2);
  shape.cap0 = caps[0];
  shape.cap1 = caps[1];
  const auto tess = nums(need(node, "tessellation", path), path + ".tessellation", 2);
  shape.rings = int(tess[0]);
  shape.around = int(tess[1]);
  if (shape.rings < 4 || shape.around < 8 || shape.around % 4 != 0)
    bad(node["tessellation"], path + ".tessellation",
        "need at least 4 rings and a multiple of 4 (>= 8) points around");
  const YAML::Node sections = need(node, "sections", path);
  for (size_t i = 0; i < sections.size(); ++i) {
    const auto v = nums(sections[i], path + ".sections[" + std::to_string(i) + "]", 8);
    Section s;
    s.t = v[0];
    s.front = v[1];
    s.back = v[2];
    s.lateral = v[3];
    s.medial = v[4];
    s.cu = v[5];
    s.cv = v[6];
    s.exponent = v[7];
    if (!shape.sections.empty() && s.t <= shape.sections.back().t)
      bad(sections[i], path + ".sections", "t must increase");
    shape.sections.push_back(s);
  }
  if (shape.sections.size() < 2 || shape.sections.front().t != 0 || shape.sections.back().t != 1)
    bad(sections, path + ".sections", "need at least two sections, from t = 0 to t = 1");
  if (const YAML::Node bumps = node["bumps"]) {
    for (size_t i = 0; i < bumps.size(); ++i) {
      const auto v = nums(bumps[i], path + ".bumps", 5);
      shape.bumps.push_back(Bump{v[0], v[1], v[2], v[3], v[4]});
    }
  }
  return shape;
}

struct Dof {
  std::string name, axis;  // axis: x, y, z, -x, -y, -z
  double min = 0, max = 0, torqueLimit = 0, kp = 0, kd = 0;
};

struct Joint {
  std::string name;
  Vec3 position{};
  std::vector<Dof> dofs;
  std::string group;
};

struct Segment {
  std::string name, kind;  // kind: de Leva / density key (upper_arm for upper_arm_l ...)
  std::string parent;
  double density = 0;
  TriangleMesh mesh;
  MassProperties props;
  Joint joint;
};

struct Contact {
  std::string name, segment;
  Vec3 position{};
  double radius = 0;
};

Vec3 axisVector(const std::string& axis) {
  const double sign = axis[0] == '-' ? -1 : 1;
  const char c = axis.back();
  return {c == 'x' ? sign : 0, c == 'y' ? sign : 0, c == 'z' ? sign : 0};
}

std::string dofSuffix(const std::string& axis) {
  const char c = axis.back();
  return c == 'x' ? "roll" : c == 'y' ? "pitch" : "yaw";
}

TriangleMesh mirrorY(const TriangleMesh& mesh) {
  TriangleMesh out = mesh;
  for (auto& v : out.vertices) v[1] = -v[1];
  for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

Vec3 mirror(const Vec3& p) { return {p[0], -p[1], p[2]}; }

std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  std::string s = buffer;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string vec(const Vec3& p) {
  return "[" + fmt("%.4f", p[0]) + ", " + fmt("%.4f", p[1]) + ", " + fmt("%.4f", p[2]) + "]";
}

// Moment of inertia of a segment about the line through `point` along unit `axis`.
double inertiaAboutLine(const MassProperties& p, const Vec3& point, const Vec3& axis) {
  const auto& I = p.inertiaAboutCom;
  double central = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) central += axis[i] * I[3 * i + j] * axis[j];
  const Vec3 r = p.centerOfMass - point;
  const double along = dot(r, axis);
  return central + p.mass * (dot(r, r) - along * along);
}

void writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw RunError("cannot write " + tmp);
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw RunError("cannot write " + tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw RunError("cannot rename " + tmp);
}

class ModelBuilder {
 public:
  ModelBuilder(const YAML::Node& root, const YAML::Node& model, const std::string& path)
      : root_(root), model_(model), path_(path) {
    name_ = need(model, "name", path).as<std::string>();
    stature_ = num(need(model, "stature", path), path + ".stature");
    mass_ = num(need(model, "mass", path), path + ".mass");
    twoPartFeet_ = need(model, "two_part_feet", path).as<bool>();
    referenceStature_ = num(need(root, "reference_stature", "root"), "reference_stature");
    referenceMass_ = num(need(root, "reference_mass", "root"), "reference_mass");
    scale_ = stature_ / referenceStature_;
  }

  void build(const std::string& outputDir);

 private:
  double frac(const std::string& key) {
    return num(need(need(model_, "landmarks", path_), key, path_ + ".landmarks"),
               path_ + ".landmarks." + key);
  }
  Vec3 landmark(const std::string& key) {
    const auto v = nums(need(need(model_, "landmarks", path_), key, path_ + ".landmarks"),
                        path_ + ".landmarks." + key, 3);
    return {v[0] * stature_, v[1] * stature_, v[2] * stature_};
  }
  // A model's own shape overrides the shared one of the same name.
  Shape shape(const std::string& key) {
    if (const YAML::Node own = model_["shapes"]; own && own[key])
      return parseShape(own[key], path_ + ".shapes." + key);
    return parseShape(need(need(root_, "shapes", "root"), key, "shapes"), "shapes." + key);
  }
  double table(const std::string& table, const std::string& key) {
    return num(need(need(model_, table, path_), key, path_ + "." + table), path_ + "." + table + "." + key);
  }
  // Scales the loft's radii until volume x density = target mass (volume ~ radius^2).
  void calibrate(std::vector<Loft*> lofts, double density, double targetMass,
                 const std::function<TriangleMesh()>& mesh) {
    for (int iteration = 0; iteration < 6; ++iteration) {
      const double m = computeMassProperties(mesh(), density).mass;
      const double factor = std::sqrt(targetMass / m);
      for (Loft* l : lofts) l->radiusScale *= factor;
      if (std::abs(factor - 1) < 1e-7) break;
    }
  }
  Joint makeJoint(const std::string& key, const std::string& side, const Vec3& position);
  void addSegment(const std::string& name, const std::string& kind, const std::string& parent,
                  const TriangleMesh& mesh, const Joint& joint) {
    Segment s;
    s.name = name;
    s.kind = kind;
    s.parent = parent;
    s.density = table("densities", kind);
    s.mesh = mesh;
    s.joint = joint;
    const std::string problem = checkClosedAndOriented(mesh);
    if (!problem.empty()) throw RunError(name_ + "/" + name + ": generated mesh " + problem);
    s.props = computeMassProperties(mesh, s.density);
    segments_.push_back(s);
  }
  void contact(const std::string& name, const std::string& segment, const Vec3& p, double r) {
    contacts_.push_back(Contact{name, segment, p, r});
  }

  YAML::Node root_, model_;
  std::string path_, name_;
  double stature_ = 0, mass_ = 0, referenceStature_ = 0, referenceMass_ = 0, scale_ = 1;
  bool twoPartFeet_ = true;
  std::vector<Segment> segments_;
  std::vector<Contact> contacts_;
};

Joint ModelBuilder::makeJoint(const std::string& key, const std::string& side,
                              const Vec3& position) {
  YAML::Node spec = need(root_, "joints", "root")[key];
  if (const YAML::Node overrides = model_["joints"]; overrides && overrides[key]) spec = overrides[key];
  if (!spec) bad(root_["joints"], "joints." + key, "missing");
  Joint j;
  j.name = side.empty() ? key : key + "_" + side;
  j.position = position;
  j.group = need(spec, "group", "joints." + key).as<std::string>();
  const YAML::Node dofs = need(spec, "dofs", "joints." + key);
  for (size_t i = 0; i < dofs.size(); ++i) {
    const std::string p = "joints." + key + ".dofs[" + std::to_string(i) + "]";
    Dof d;
    d.axis = need(dofs[i], "axis", p).as<std::string>();
    static const std::set<std::string> axes{"x", "y", "z", "-x", "-y", "-z"};
    if (!axes.count(d.axis)) bad(dofs[i]["axis"], p + ".axis", "must be one of x y z -x -y -z");
    d.name = j.name + "_" + dofSuffix(d.axis);
    d.min = num(need(dofs[i], "min", p), p + ".min");
    d.max = num(need(dofs[i], "max", p), p + ".max");
    // The right side is the mirror image (y -> -y) of the left: rotations about x and z
    // change sense, rotations about y keep it.
    if (side == "r" && d.axis.back() != 'y') {
      const double lo = -d.max, hi = -d.min;
      d.min = lo;
      d.max = hi;
    }
    d.torqueLimit = std::round(10 * num(need(dofs[i], "torque_limit", p), p) * mass_ / referenceMass_) / 10;
    j.dofs.push_back(d);
  }
  // Rules the sim relies on: 2 DOF perpendicular, 3 DOF right-handed (c = a x b).
  if (j.dofs.size() == 2 && dot(axisVector(j.dofs[0].axis), axisVector(j.dofs[1].axis)) != 0)
    bad(spec, "joints." + key, "two DOF axes must be perpendicular");
  if (j.dofs.size() == 3) {
    const Vec3 c = cross(axisVector(j.dofs[0].axis), axisVector(j.dofs[1].axis));
    if (c != axisVector(j.dofs[2].axis)) bad(spec, "joints." + key, "third axis must be first x second");
  }
  return j;
}

void ModelBuilder::build(const std::string& outputDir) {
  const double H = stature_, S = scale_;
  const double M = mass_;
  auto targetMass = [&](const std::string& kind) { return table("mass_fractions", kind) / 100 * M; };
  auto density = [&](const std::string& kind) { return table("densities", kind); };
  const Vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};

  // Landmarks (left side where sided), model frame.
  const Vec3 waist = landmark("waist"), neck = landmark("neck"), shoulder = landmark("shoulder");
  const Vec3 hip = landmark("hip");
  const double kneeZ = frac("knee_z") * H, ankleZ = frac("ankle_z") * H;
  const double abduction = frac("arm_abduction_deg") * M_PI / 180;
  const Vec3 armAxis{0, std::sin(abduction), -std::cos(abduction)};
  const Vec3 armLateral{0, std::cos(abduction), std::sin(abduction)};
  const Vec3 elbow = shoulder + (frac("upper_arm_length") * H) * armAxis;
  const Vec3 wrist = elbow + (frac("forearm_length") * H) * armAxis;
  const Vec3 fingertip = wrist + (frac("hand_length") * H) * armAxis;
  const Vec3 knee{hip[0], hip[1], kneeZ}, ankle{hip[0], hip[1], ankleZ};
  const double footLength = frac("foot_length") * H;
  const double heelX = ankle[0] - frac("heel_behind_ankle") * footLength;
  const double ballT = frac("ball");
  auto extent = [&](const std::string& key) {
    return nums(need(need(model_, "extents", path_), key, path_ + ".extents"), path_ + ".extents." + key, 2);
  };
  auto vertical = [&](const std::string& key, double x, double top = -1) {
    const auto e = extent(key);
    Loft l;
    l.start = {x, 0, e[0] * H};
    l.end = {x, 0, top > 0 ? top : e[1] * H};
    l.u = X;
    l.v = Y;
    l.shape = shape(key);
    l.scale = S;
    return l;
  };
  // A limb part along proximal -> distal, extended by `extent` (m, reference) at both ends.
  auto limb = [&](const std::string& key, const Vec3& proximal, const Vec3& distal, const Vec3& v) {
    const auto e = extent(key);
    const Vec3 w = normalize(distal - proximal);
    Loft l;
    l.start = proximal - (e[0] * S) * w;
    l.end = distal + (e[1] * S) * w;
    l.u = X;
    l.v = v;
    l.shape = shape(key);
    l.scale = S;
    return l;
  };

  Loft pelvis = vertical("pelvis", 0);
  Loft torso = vertical("torso", 0);
  Loft head = vertical("head", 0, H);  // the vertex of the skull is the stature
  Loft upperArm = limb("upper_arm", shoulder, elbow, armLateral);
  Loft forearm = limb("forearm", elbow, wrist, armLateral);
  Loft hand = limb("hand", wrist, fingertip, armLateral);
  Loft thigh = limb("thigh", hip, knee, Y);
  Loft shank = limb("shank", knee, ankle, Y);
  Loft foot;
  foot.start = {heelX, hip[1], 0};
  foot.end = {heelX + footLength, hip[1], 0};
  foot.u = Z;
  foot.v = Y;
  foot.shape = shape("foot");
  foot.scale = S;
  foot.sole = true;

  for (auto [loft, kind] : std::vector<std::pair<Loft*, std::string>>{
           {&pelvis, "pelvis"}, {&torso, "torso"}, {&head, "head"}, {&upperArm, "upper_arm"},
           {&forearm, "forearm"}, {&hand, "hand"}, {&thigh, "thigh"}, {&shank, "shank"}}) {
    Loft* l = loft;
    calibrate({l}, density(kind), targetMass(kind), [l] { return l->mesh(); });
  }
  // Foot and toes share one loft (and one scale) so the two parts meet without a step at the
  // ball; de Leva's foot fraction covers both.
  calibrate({&foot}, density("foot"), targetMass("foot"), [&] { return foot.mesh(); });

  const Joint none;
  auto both = [&](const std::string& base, const std::string& kind, const std::string& parentBase,
                  const TriangleMesh& left, const std::string& jointKey, const Vec3& jointLeft) {
    for (const std::string side : {"l", "r"}) {
      const std::string parent =
          parentBase == "pelvis" || parentBase == "torso" ? parentBase : parentBase + "_" + side;
      addSegment(base + "_" + side, kind, parent, side == "l" ? left : mirrorY(left),
                 makeJoint(jointKey, side, side == "l" ? jointLeft : mirror(jointLeft)));
    }
  };
  // Feet: lowest vertex exactly on the ground.
  TriangleMesh footMesh = twoPartFeet_ ? foot.mesh(0, ballT) : foot.mesh();
  TriangleMesh toesMesh = twoPartFeet_ ? foot.mesh(ballT, 1) : TriangleMesh{};
  double minZ = 1e9;
  for (const auto* m : {&footMesh, &toesMesh})
    for (const auto& v : m->vertices) minZ = std::min(minZ, v[2]);
  for (auto* m : {&footMesh, &toesMesh})
    for (auto& v : m->vertices) {
      v[2] -= minZ;
      if (std::abs(v[2]) < 1e-12) v[2] = 0;
    }

  addSegment("pelvis", "pelvis", "", pelvis.mesh(), none);
  addSegment("torso", "torso", "pelvis", torso.mesh(), makeJoint("waist", "", waist));
  addSegment("head", "head", "torso", head.mesh(), makeJoint("neck", "", neck));
  both("upper_arm", "upper_arm", "torso", upperArm.mesh(), "shoulder", shoulder);
  both("forearm", "forearm", "upper_arm", forearm.mesh(), "elbow", elbow);
  both("hand", "hand", "forearm", hand.mesh(), "wrist", wrist);
  both("thigh", "thigh", "pelvis", thigh.mesh(), "hip", hip);
  both("shank", "shank", "thigh", shank.mesh(), "knee", knee);
  const Vec3 ankleJoint{ankle[0], ankle[1], ankle[2]};
  both("foot", "foot", "shank", footMesh, "ankle", ankleJoint);
  if (twoPartFeet_) {
    const Vec3 ball = foot.centre(ballT) - Vec3{0, 0, minZ};
    both("toes", "toes", "foot", toesMesh, "toe", ball);
  }

  // Contact spheres: centres one radius inside the surface along its normal; the sole
  // spheres touch z = 0.
  const YAML::Node radii = need(model_, "contact_radii", path_);
  auto radius = [&](const std::string& k) { return num(need(radii, k, path_ + ".contact_radii"), k) * S; };
  auto inside = [](const Loft& l, double t, double thetaDeg, double r) {
    const double th = thetaDeg * M_PI / 180;
    return l.point(t, th) - r * l.normal(t, th);
  };
  auto sided = [&](const std::string& name, const std::string& segment, const Vec3& left, double r) {
    contact(segment + "_l_" + name, segment + "_l", left, r);
    contact(segment + "_r_" + name, segment + "_r", mirror(left), r);
  };
  {
    auto sole = [&](double t, double lateralFraction, double r) {
      const Vec3 c = foot.centre(t);
      const Vec3 lateralPoint = foot.point(t, M_PI / 2), medialPoint = foot.point(t, -M_PI / 2);
      const double y = lateralFraction >= 0 ? c[1] + lateralFraction * (lateralPoint[1] - c[1])
                                            : c[1] - lateralFraction * (medialPoint[1] - c[1]);
      return Vec3{c[0], y, r};
    };
    const double rh = radius("heel"), rb = radius("ball"), rt = radius("toe");
    const double heelT = frac("heel_contact"), ballContactT = ballT - frac("ball_contact_back");
    sided("heel_medial", "foot", sole(heelT, -0.5, rh), rh);
    sided("heel_lateral", "foot", sole(heelT, 0.5, rh), rh);
    sided("ball_medial", "foot", sole(ballContactT, -0.6, rb), rb);
    sided("ball_lateral", "foot", sole(ballContactT, 0.6, rb), rb);
    sided("toe_tip", twoPartFeet_ ? "toes" : "foot", sole(frac("toe_contact"), -0.3, rt), rt);
  }
  sided("palm", "hand", inside(hand, 0.35, -90, radius("palm")), radius("palm"));
  sided("knee", "shank", inside(shank, 0.10, 0, radius("knee")), radius("knee"));
  sided("elbow", "forearm", inside(forearm, 0.08, 180, radius("elbow")), radius("elbow"));
  contact("pelvis_buttock_l", "pelvis", inside(pelvis, 0.3, 150, radius("buttock")), radius("buttock"));
  contact("pelvis_buttock_r", "pelvis", inside(pelvis, 0.3, -150, radius("buttock")), radius("buttock"));
  contact("torso_back_l", "torso", inside(torso, 0.75, 145, radius("back")), radius("back"));
  contact("torso_back_r", "torso", inside(torso, 0.75, -145, radius("back")), radius("back"));
  contact("head_top", "head", head.centre(1.0) - Vec3{0, 0, radius("head")}, radius("head"));

  // Gains: I_eff about each DOF axis through the joint, of the segments distal to the joint.
  std::map<std::string, std::vector<int>> children;
  for (size_t i = 0; i < segments_.size(); ++i) children[segments_[i].parent].push_back(int(i));
  const YAML::Node gains = need(root_, "gains", "root");
  double totalMass = 0;
  for (const auto& s : segments_) totalMass += s.props.mass;
  for (auto& s : segments_) {
    if (s.parent.empty()) continue;
    std::vector<int> subtree, stack{int(&s - segments_.data())};
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      subtree.push_back(k);
      for (int c : children[segments_[k].name]) stack.push_back(c);
    }
    const YAML::Node g = need(gains, s.joint.group, "gains");
    const double omega = num(need(g, "omega", "gains." + s.joint.group), "omega");
    const double zeta = num(need(g, "zeta", "gains." + s.joint.group), "zeta");
    for (auto& d : s.joint.dofs) {
      double inertia = 0;
      for (int k : subtree)
        inertia += inertiaAboutLine(segments_[k].props, s.joint.position, axisVector(d.axis));
      d.kp = inertia * omega * omega;
      d.kd = 2 * zeta * std::sqrt(d.kp * inertia);
    }
  }

  // Output.
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(outputDir) / name_;
  fs::create_directories(dir / "meshes");
  double height = 0;
  for (const auto& s : segments_)
    for (const auto& v : s.mesh.vertices) height = std::max(height, v[2]);
  std::ostringstream y;
  y << "# Generated by assets/generator/make_human from assets/generator/human_params.yaml - do not edit by hand.\n";
  y << "name: " << name_ << "\n";
  y << "height: " << fmt("%.4f", height) << "            # m, highest vertex (stature)\n";
  y << "mass: " << fmt("%.3f", totalMass) << "              # kg, sum of computed segment masses (informational)\n";
  y << "segments:               # parents before children; the first segment is the root (free joint)\n";
  for (const auto& s : segments_) {
    const std::string file = "meshes/" + s.name + ".obj";
    writeObj((dir / file).string(), s.mesh,
             "Generated by assets/generator/make_human from assets/generator/human_params.yaml - do not edit by hand.\n" +
                 name_ + " " + s.name + ": model frame (Z up, X forward, Y left), metres, " +
                 std::to_string(s.mesh.triangles.size()) + " triangles");
    y << "  - name: " << s.name << "\n";
    y << "    mesh: " << file << "\n";
    y << "    density: " << fmt("%.0f", s.density) << "\n";
    y << "    parent: " << (s.parent.empty() ? "\"\"" : s.parent) << "\n";
    y << "    # computed: mass " << fmt("%.4f", s.props.mass) << " kg, centre of mass "
      << vec(s.props.centerOfMass) << "\n";
    if (s.parent.empty()) continue;
    y << "    joint:\n";
    y << "      name: " << s.joint.name << "\n";
    y << "      position: " << vec(s.joint.position) << "\n";
    y << "      dofs:\n";
    for (const auto& d : s.joint.dofs)
      y << "        - {name: " << d.name << ", axis: " << d.axis << ", min: " << fmt("%.0f", d.min)
        << ", max: " << fmt("%.0f", d.max) << ", torque_limit: " << fmt("%.1f", d.torqueLimit)
        << ", kp: " << fmt("%.4f", d.kp) << ", kd: " << fmt("%.4f", d.kd) << "}\n";
  }
  y << "contacts:               # spheres for compliant ground contact and fall detection; centre in the model frame\n";
  for (const auto& c : contacts_)
    y << "  - {name: " << c.name << ", segment: " << c.segment << ", position: " << vec(c.position)
      << ", radius: " << fmt("%.4f", c.radius) << "}\n";
  writeAtomically((dir / "model.yaml").string(), y.str());

  std::printf("%s: height %.4f m, mass %.3f kg (target %.1f)\n", name_.c_str(), height, totalMass, M);
  for (const auto& s : segments_)
    std::printf("  %-12s %6zu triangles  %7.4f kg  %5.2f %%\n", s.name.c_str(), s.mesh.triangles.size(),
                s.props.mass, 100 * s.props.mass / totalMass);
}

}  // namespace
}  // namespace athletics::generator

int main(int argc, char** argv) {
  using namespace athletics;
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_human PARAMS.yaml OUTPUT_DIR (e.g. assets/generator/human_params.yaml assets/models)\n");
    return kExitBadInput;
  }
  try {
    generator::gParamsPath = argv[1];
    if (!std::filesystem::exists(argv[1]))
      throw InputError(SourceLocation{argv[1], 0, 0}, "", "parameter file not found");
    YAML::Node root;
    try {
      root = YAML::LoadFile(argv[1]);
    } catch (const YAML::Exception& e) {
      throw InputError(SourceLocation{argv[1], e.mark.line + 1, e.mark.column + 1}, "", e.msg);
    }
    const YAML::Node models = generator::need(root, "models", "root");
    for (size_t i = 0; i < models.size(); ++i) {
      generator::ModelBuilder builder(root, models[i], "models[" + std::to_string(i) + "]");
      builder.build(argv[2]);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_human: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}
