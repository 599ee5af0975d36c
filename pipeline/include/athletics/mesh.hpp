// Closed triangle meshes and their uniform-density mass properties.
// Used by the sim stage (segment masses and inertias, as the paper computes them from the
// graphical models) and by the asset generator.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace athletics {

struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;  // m, in the file's (model) frame
  std::vector<std::array<int, 3>> triangles;    // counter-clockwise seen from outside
};

// Loads every mesh of a file through assimp (triangulated, identical vertices joined), in the
// file's own frame. Throws InputError naming the file if it is missing, unreadable, has no
// triangles or has out-of-range indices.
TriangleMesh loadTriangleMesh(const std::string& path);

// Writes a Wavefront OBJ atomically (temporary file, then rename), fixed number format so the
// same mesh gives the same bytes.
void writeObj(const std::string& path, const TriangleMesh& mesh, const std::string& comment);

struct MassProperties {
  double volume = 0;                    // m³
  double mass = 0;                      // kg
  std::array<double, 3> centerOfMass{}; // m, mesh frame
  // Inertia tensor about the centre of mass, mesh-frame axes, kg·m²:
  // row-major {Ixx, Ixy, Ixz, Iyx, Iyy, Iyz, Izx, Izy, Izz} with Ixy = -∫xy dm.
  std::array<double, 9> inertiaAboutCom{};
};

// Mirtich (1996) polyhedral mass properties of a closed, consistently outward-oriented mesh of
// uniform density (kg/m³). Throws InputError if the enclosed volume is not positive.
MassProperties computeMassProperties(const TriangleMesh& mesh, double density);

// Checks a mesh is closed and consistently oriented: every undirected edge is shared by
// exactly two triangles that traverse it in opposite directions. Returns "" if fine, or a
// description of the first problem.
std::string checkClosedAndOriented(const TriangleMesh& mesh);

}  // namespace athletics
