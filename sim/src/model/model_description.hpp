// A human model description, assets/models/NAME/model.yaml (format: docs/models.md): the
// segments, the joints that connect them, their controlled DOF with limits and PD gains,
// and the contact spheres. Everything in the model frame of the reference standing pose
// (Z up, X forward, Y left, origin on the ground between the feet).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "athletics/mesh.hpp"

namespace athletics::sim {

using Vec3d = std::array<double, 3>;

struct DofDescription {
  std::string name;        // e.g. "hip_l_pitch"
  Vec3d axis{0, 0, 1};     // signed unit axis, model frame
  double minRad = 0, maxRad = 0;
  double torqueLimit = 0;  // N·m
  double kp = 0;           // N·m/rad   (equation 7)
  double kd = 0;           // N·m·s/rad (equation 7)
};

struct JointDescription {
  std::string name;            // e.g. "hip_l"
  Vec3d position{0, 0, 0};     // m, model frame
  std::vector<DofDescription> dofs;  // 1, 2 or 3, applied in order as body-fixed rotations
};

struct SegmentDescription {
  std::string name;
  std::string meshPath;        // absolute
  double density = 1000;       // kg/m³
  int parent = -1;             // index into segments; -1 for the root
  JointDescription joint;      // empty for the root
  bool welded = false;         // rigidly fixed to its parent by the configuration (no DOF)
  MassProperties massProperties;  // computed from the mesh (Mirtich 1996) at load time
};

struct ContactSphere {
  std::string name;            // unique in the model, e.g. "foot_l_heel_medial"
  int segment = -1;
  Vec3d center{0, 0, 0};       // m, model frame
  double radius = 0.02;        // m
};

struct ModelDescription {
  std::string name;
  std::string file;            // absolute path of model.yaml
  std::vector<std::string> sourceFiles;  // model.yaml and every mesh: inputs of the sim hash
  std::vector<SegmentDescription> segments;  // parents before children
  std::vector<ContactSphere> contacts;
  double totalMass = 0;        // kg, from the meshes

  std::string configuration;   // "" = the whole model
  int segmentIndex(const std::string& name) const;  // -1 if absent
  int dofCount() const;
  int segmentCount() const;    // segments that move on their own (welded ones are part of their parent)
};

// The files a model consists of (model.yaml, then each segment's mesh), read without loading
// the meshes: what the sim stage hashes. Throws InputError if model.yaml is unreadable.
std::vector<std::string> modelSourceFiles(const std::string& modelYamlPath);

// Loads model.yaml and every mesh it names; computes each segment's mass properties.
// Throws InputError (file:line:col) on anything malformed.
ModelDescription loadModelDescription(const std::string& modelYamlPath);

// Restricts a model to one of the controlled-DOF configurations of the paper's Figure 2
// (runner, gymnast, bicyclist) listed in assets/models/configurations.yaml: locks the DOF a
// joint does not keep and welds the segments the configuration merges into their parents.
// Throws InputError for an unknown configuration or one the model cannot take.
void applyConfiguration(ModelDescription& model, const std::string& configurationsYamlPath, const std::string& name);

}  // namespace athletics::sim
