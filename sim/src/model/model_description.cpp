#include "model/model_description.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "athletics/errors.hpp"

namespace athletics::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// model.yaml is generated, but a hand edit must still fail with a location, not a crash.
struct Reader {
  std::string file;

  SourceLocation at(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    return {file, mark.line + 1, mark.column + 1};
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& what) const {
    throw InputError(at(node), path, what);
  }
  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& path) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping");
    YAML::Node value = map[key];
    if (!value) fail(map, path, "missing required key '" + key + "'");
    return value;
  }
  double number(const YAML::Node& map, const std::string& key, const std::string& path) const {
    YAML::Node value = require(map, key, path);
    try {
      const double x = value.as<double>();
      if (!std::isfinite(x)) fail(value, path + "." + key, "must be a finite number");
      return x;
    } catch (const YAML::BadConversion&) {
      fail(value, path + "." + key, "expected a number");
    }
  }
  std::string text(const YAML::Node& map, const std::string& key, const std::string& path) const {
    YAML::Node value = require(map, key, path);
    if (!value.IsScalar()) fail(value, path + "." + key, "expected a string");
    return value.as<std::string>();
  }
  Vec3d vec3(const YAML::Node& map, const std::string& key, const std::string& path) const {
    YAML::Node value = require(map, key, path);
    if (!value.IsSequence() || value.size() != 3) fail(value, path + "." + key, "expected [x, y, z]");
    Vec3d v{};
    for (int i = 0; i < 3; ++i) {
      try {
        v[i] = value[i].as<double>();
      } catch (const YAML::BadConversion&) {
        fail(value[i], path + "." + key, "expected a number");
      }
    }
    return v;
  }
};

Vec3d parseAxis(const Reader& reader, const YAML::Node& dof, const std::string& path) {
  const std::string name = reader.text(dof, "axis", path);
  const YAML::Node node = dof["axis"];
  const bool negative = !name.empty() && name[0] == '-';
  const std::string letter = negative ? name.substr(1) : name;
  Vec3d axis{0, 0, 0};
  if (letter == "x") axis[0] = 1;
  else if (letter == "y") axis[1] = 1;
  else if (letter == "z") axis[2] = 1;
  else reader.fail(node, path + ".axis", "'" + name + "' is not an axis; allowed: x, y, z, -x, -y, -z");
  if (negative) for (double& c : axis) c = -c;
  return axis;
}

JointDescription parseJoint(const Reader& reader, const YAML::Node& node, const std::string& path) {
  JointDescription joint;
  joint.name = reader.text(node, "name", path);
  joint.position = reader.vec3(node, "position", path);
  const YAML::Node dofs = reader.require(node, "dofs", path);
  if (!dofs.IsSequence() || dofs.size() < 1 || dofs.size() > 3)
    reader.fail(dofs, path + ".dofs", "expected a list of 1 to 3 DOF");
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    const std::string dofPath = path + ".dofs[" + std::to_string(i) + "]";
    DofDescription dof;
    dof.name = reader.text(dofs[i], "name", dofPath);
    dof.axis = parseAxis(reader, dofs[i], dofPath);
    dof.minRad = reader.number(dofs[i], "min", dofPath) * kDegToRad;
    dof.maxRad = reader.number(dofs[i], "max", dofPath) * kDegToRad;
    dof.torqueLimit = reader.number(dofs[i], "torque_limit", dofPath);
    dof.kp = reader.number(dofs[i], "kp", dofPath);
    dof.kd = reader.number(dofs[i], "kd", dofPath);
    if (dof.minRad > dof.maxRad) reader.fail(dofs[i], dofPath, "min is greater than max");
    if (dof.torqueLimit <= 0 || dof.kp < 0 || dof.kd < 0)
      reader.fail(dofs[i], dofPath, "torque_limit must be > 0 and kp, kd >= 0");
    joint.dofs.push_back(dof);
  }
  return joint;
}

}  // namespace

int ModelDescription::segmentIndex(const std::string& segmentName) const {
  for (std::size_t i = 0; i < segments.size(); ++i)
    if (segments[i].name == segmentName) return static_cast<int>(i);
  return -1;
}

int ModelDescription::segmentCount() const {
  int count = 0;
  for (const SegmentDescription& segment : segments) count += segment.welded ? 0 : 1;
  return count;
}

int ModelDescription::dofCount() const {
  int count = 0;
  for (const SegmentDescription& segment : segments) count += static_cast<int>(segment.joint.dofs.size());
  return count;
}

namespace {
YAML::Node loadModelYaml(const std::string& modelYamlPath) {
  if (!std::filesystem::exists(modelYamlPath)) throw InputError({modelYamlPath, 0, 0}, "", "model description not found");
  try {
    return YAML::LoadFile(modelYamlPath);
  } catch (const YAML::Exception& error) {
    throw InputError({modelYamlPath, error.mark.line + 1, error.mark.column + 1}, "", error.msg);
  }
}
}  // namespace

std::vector<std::string> modelSourceFiles(const std::string& modelYamlPath) {
  namespace fs = std::filesystem;
  const Reader reader{modelYamlPath};
  const YAML::Node root = loadModelYaml(modelYamlPath);
  const fs::path file = fs::absolute(modelYamlPath);
  std::vector<std::string> files{file.string()};
  const YAML::Node segments = reader.require(root, "segments", "");
  for (std::size_t i = 0; i < segments.size(); ++i)
    files.push_back((file.parent_path() / reader.text(segments[i], "mesh", "segments[" + std::to_string(i) + "]")).lexically_normal().string());
  return files;
}

ModelDescription loadModelDescription(const std::string& modelYamlPath) {
  namespace fs = std::filesystem;
  const Reader reader{modelYamlPath};
  const YAML::Node root = loadModelYaml(modelYamlPath);
  ModelDescription model;
  model.file = fs::absolute(modelYamlPath).string();
  model.sourceFiles.push_back(model.file);
  model.name = reader.text(root, "name", "");
  const fs::path folder = fs::path(model.file).parent_path();

  const YAML::Node segments = reader.require(root, "segments", "");
  if (!segments.IsSequence() || segments.size() == 0) reader.fail(segments, "segments", "expected a list of segments");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string path = "segments[" + std::to_string(i) + "]";
    const YAML::Node node = segments[i];
    SegmentDescription segment;
    segment.name = reader.text(node, "name", path);
    if (model.segmentIndex(segment.name) >= 0) reader.fail(node, path + ".name", "duplicate segment '" + segment.name + "'");
    segment.meshPath = (folder / reader.text(node, "mesh", path)).lexically_normal().string();
    segment.density = reader.number(node, "density", path);
    const std::string parent = reader.text(node, "parent", path);
    if (i == 0) {
      if (!parent.empty()) reader.fail(node["parent"], path + ".parent", "the first segment is the root: parent must be \"\"");
    } else {
      segment.parent = model.segmentIndex(parent);
      if (segment.parent < 0)
        reader.fail(node["parent"], path + ".parent", "'" + parent + "' is not an earlier segment (parents come before children)");
      segment.joint = parseJoint(reader, reader.require(node, "joint", path), path + ".joint");
    }
    segment.massProperties = computeMassProperties(loadTriangleMesh(segment.meshPath), segment.density);
    model.totalMass += segment.massProperties.mass;
    model.sourceFiles.push_back(segment.meshPath);
    model.segments.push_back(std::move(segment));
  }

  const YAML::Node contacts = reader.require(root, "contacts", "");
  if (!contacts.IsSequence()) reader.fail(contacts, "contacts", "expected a list of contact spheres");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string path = "contacts[" + std::to_string(i) + "]";
    ContactSphere sphere;
    sphere.name = reader.text(contacts[i], "name", path);
    const std::string segment = reader.text(contacts[i], "segment", path);
    sphere.segment = model.segmentIndex(segment);
    if (sphere.segment < 0) reader.fail(contacts[i]["segment"], path + ".segment", "unknown segment '" + segment + "'");
    sphere.center = reader.vec3(contacts[i], "position", path);
    sphere.radius = reader.number(contacts[i], "radius", path);
    if (sphere.radius <= 0) reader.fail(contacts[i]["radius"], path + ".radius", "must be > 0");
    model.contacts.push_back(sphere);
  }
  return model;
}

void applyConfiguration(ModelDescription& model, const std::string& configurationsYamlPath, const std::string& name) {
  const Reader reader{configurationsYamlPath};
  const YAML::Node root = loadModelYaml(configurationsYamlPath);
  const YAML::Node all = reader.require(root, "configurations", "");
  const YAML::Node configuration = all[name];
  if (!configuration) reader.fail(all, "configurations", "no configuration '" + name + "'");
  const std::string path = "configurations." + name;
  const auto segmentNamed = [&](const YAML::Node& node, const std::string& where) {
    const int index = model.segmentIndex(node.as<std::string>());
    if (index < 0)
      reader.fail(node, where, "model '" + model.name + "' has no segment '" + node.as<std::string>() + "', which the " + name +
                                   " configuration needs");
    return index;
  };
  for (const YAML::Node& segment : configuration["requires"]) segmentNamed(segment, path + ".requires");
  for (const YAML::Node& segment : configuration["weld"]) {
    const int index = model.segmentIndex(segment.as<std::string>());
    if (index <= 0) continue;  // a model without this segment already has it merged
    model.segments[index].welded = true;
    model.segments[index].joint.dofs.clear();
  }
  for (const auto& entry : configuration["keep"]) {
    const std::string jointName = entry.first.as<std::string>();
    JointDescription* joint = nullptr;
    for (SegmentDescription& segment : model.segments)
      if (segment.joint.name == jointName) joint = &segment.joint;
    if (!joint) reader.fail(entry.first, path + ".keep", "model '" + model.name + "' has no joint '" + jointName + "'");
    std::vector<DofDescription> kept;
    for (const YAML::Node& dofName : entry.second) {
      const auto found = std::find_if(joint->dofs.begin(), joint->dofs.end(),
                                      [&](const DofDescription& dof) { return dof.name == dofName.as<std::string>(); });
      if (found == joint->dofs.end())
        reader.fail(dofName, path + ".keep." + jointName, "joint '" + jointName + "' has no DOF '" + dofName.as<std::string>() + "'");
      kept.push_back(*found);
    }
    joint->dofs = kept;
  }
  model.configuration = name;
  model.sourceFiles.push_back(std::filesystem::absolute(configurationsYamlPath).string());
}

}  // namespace athletics::sim
