// Triangle mesh I/O (assimp in, OBJ out) and polyhedral mass properties.
#include "athletics/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <unordered_map>

#include "athletics/errors.hpp"

namespace athletics {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(SourceLocation{path, 0, 0}, "", what);
}

// Appends every mesh referenced by `node` and its children, with the accumulated node
// transform applied, welding vertices at exactly equal positions so that a closed surface
// split over several assimp meshes stays closed.
void collectNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parentTransform,
                 std::map<std::array<double, 3>, int>& weld, TriangleMesh& out,
                 const std::string& path) {
  const aiMatrix4x4 transform = parentTransform * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    std::vector<int> index(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      const std::array<double, 3> key{double(p.x), double(p.y), double(p.z)};
      auto it = weld.find(key);
      if (it == weld.end()) {
        it = weld.emplace(key, int(out.vertices.size())).first;
        out.vertices.push_back(key);
      }
      index[v] = it->second;
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no volume
      std::array<int, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)
          fail(path, "face " + std::to_string(f) + " has a vertex index out of range");
        tri[k] = index[face.mIndices[k]];
      }
      out.triangles.push_back(tri);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collectNode(scene, node->mChildren[c], transform, weld, out, path);
}

// Fixed-point text of a coordinate; "-0.000000" is written as "0.000000" so that values
// which round to zero give the same bytes whatever their sign.
std::string formatCoordinate(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", value);
  std::string text = buffer;
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

}  // namespace

TriangleMesh loadTriangleMesh(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, "cannot open the mesh file (missing or unreadable)");
  }
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    fail(path, std::string("cannot read the mesh: ") + importer.GetErrorString());
  TriangleMesh mesh;
  std::map<std::array<double, 3>, int> weld;
  collectNode(scene, scene->mRootNode, aiMatrix4x4(), weld, mesh, path);
  if (mesh.triangles.empty()) fail(path, "the file holds no triangles");
  return mesh;
}

void writeObj(const std::string& path, const TriangleMesh& mesh, const std::string& comment) {
  const std::string temporary = path + ".tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) throw RunError("cannot write " + temporary);
  std::string text;
  text.reserve(mesh.vertices.size() * 36 + mesh.triangles.size() * 20 + 256);
  if (!comment.empty()) {
    size_t start = 0;
    while (start <= comment.size()) {
      const size_t end = comment.find('\n', start);
      text += "# " + comment.substr(start, end == std::string::npos ? std::string::npos : end - start) + "\n";
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  for (const auto& v : mesh.vertices)
    text += "v " + formatCoordinate(v[0]) + " " + formatCoordinate(v[1]) + " " +
            formatCoordinate(v[2]) + "\n";
  for (const auto& t : mesh.triangles)
    text += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
            std::to_string(t[2] + 1) + "\n";
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    throw RunError("cannot write " + temporary);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw RunError("cannot rename " + temporary + " to " + path);
  }
}

// The volume integrals of Mirtich (1996) — ∫1, ∫x_i, ∫x_i x_j over the polyhedron — evaluated
// by the divergence theorem as a sum over signed tetrahedra (reference point, triangle), which
// is exact for polyhedra. For a tetrahedron with one vertex at the origin and the others
// a, b, c, with d = a·(b×c):  ∫dV = d/6,  ∫x_i dV = d/24 Σ_k p_k,i,
// ∫x_i x_j dV = d/120 (Σ_k p_k,i p_k,j + S_i S_j) with S = a + b + c.
MassProperties computeMassProperties(const TriangleMesh& mesh, double density) {
  const int n = int(mesh.vertices.size());
  // Integrate about the vertex centroid to keep the sums well conditioned far from the origin.
  std::array<double, 3> origin{0, 0, 0};
  for (const auto& v : mesh.vertices)
    for (int i = 0; i < 3; ++i) origin[i] += v[i] / std::max(n, 1);
  double volume = 0;
  std::array<double, 3> first{0, 0, 0};
  double second[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (const auto& t : mesh.triangles) {
    std::array<double, 3> p[3];
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n)
        throw InputError(SourceLocation{}, "", "mesh triangle has a vertex index out of range");
      for (int i = 0; i < 3; ++i) p[k][i] = mesh.vertices[t[k]][i] - origin[i];
    }
    const double d = p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                     p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                     p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
    volume += d / 6;
    double s[3];
    for (int i = 0; i < 3; ++i) {
      s[i] = p[0][i] + p[1][i] + p[2][i];
      first[i] += d / 24 * s[i];
    }
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j)
        second[i][j] +=
            d / 120 * (p[0][i] * p[0][j] + p[1][i] * p[1][j] + p[2][i] * p[2][j] + s[i] * s[j]);
  }
  if (!(volume > 0))
    throw InputError(SourceLocation{}, "",
                     "mesh encloses no positive volume (" + std::to_string(volume) +
                         " m^3): it must be closed and oriented outward");
  MassProperties result;
  result.volume = volume;
  result.mass = density * volume;
  std::array<double, 3> com{};
  for (int i = 0; i < 3; ++i) com[i] = first[i] / volume;
  // Central second moments C_ij = ∫(x_i - c_i)(x_j - c_j) dm.
  double c[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      c[i][j] = density * (second[i][j] - volume * com[i] * com[j]);
      c[j][i] = c[i][j];
    }
  const double trace = c[0][0] + c[1][1] + c[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      result.inertiaAboutCom[3 * i + j] = (i == j) ? trace - c[i][i] : -c[i][j];
  for (int i = 0; i < 3; ++i) result.centerOfMass[i] = com[i] + origin[i];
  return result;
}

std::string checkClosedAndOriented(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return "mesh has no triangles";
  const long long n = static_cast<long long>(mesh.vertices.size());
  std::unordered_map<long long, int> directed;  // key a*n+b -> uses of the directed edge a->b
  directed.reserve(mesh.triangles.size() * 3 * 2);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= n)
        return "triangle " + std::to_string(f) + " has vertex index " + std::to_string(t[k]) +
               " out of range";
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return "triangle " + std::to_string(f) + " is degenerate (repeated vertex)";
    for (int k = 0; k < 3; ++k) {
      const long long a = t[k], b = t[(k + 1) % 3];
      if (++directed[a * n + b] > 1)
        return "edge " + std::to_string(a) + "-" + std::to_string(b) +
               " is traversed twice in the same direction (inconsistent orientation or more "
               "than two triangles at an edge), second time by triangle " +
               std::to_string(f);
    }
  }
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const long long a = t[k], b = t[(k + 1) % 3];
      if (directed.find(b * n + a) == directed.end())
        return "edge " + std::to_string(a) + "-" + std::to_string(b) + " of triangle " +
               std::to_string(f) + " has no opposite triangle (mesh is open)";
    }
  }
  return "";
}

}  // namespace athletics
