#include "meshes.hpp"

#include <cmath>

#include "athletics/errors.hpp"

namespace athletics::render {

RenderMesh buildRenderMesh(const TriangleMesh& mesh, const D3& origin, const std::string& path) {
  auto fail = [&](const std::string& what) { throw InputError(SourceLocation{path, 0, 0}, "", what); };
  RenderMesh out;
  out.path = path;
  out.positions.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) fail("a vertex coordinate is not finite");
    out.positions.push_back(V3{float(v[0] - origin[0]), float(v[1] - origin[1]), float(v[2] - origin[2])});
  }
  out.normals.assign(out.positions.size(), V3{0, 0, 0});
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || size_t(t[k]) >= out.positions.size()) fail("a triangle has a vertex index out of range");
    const V3 a = out.positions[t[0]], b = out.positions[t[1]], c = out.positions[t[2]];
    // The cross product's length is twice the area: summing it weights normals by area.
    const V3 n = cross(b - a, c - a);
    if (!(length(n) > 0)) continue;  // zero area: Embree would never hit it anyway
    out.triangles.push_back({uint32_t(t[0]), uint32_t(t[1]), uint32_t(t[2])});
    for (int k = 0; k < 3; ++k) out.normals[t[k]] += n;
  }
  if (out.triangles.empty()) fail("the mesh has no triangles with a non-zero area");
  for (V3& n : out.normals) n = normalize(n);
  return out;
}

RenderMesh loadRenderMesh(const std::string& path) { return buildRenderMesh(loadTriangleMesh(path), {0, 0, 0}, path); }

}  // namespace athletics::render
