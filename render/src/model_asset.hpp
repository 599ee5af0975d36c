// What the renderer needs of a human model (assets/models/MODEL/model.yaml, docs/models.md):
// each segment's mesh, moved into the segment's body frame so the sim cache's X_GB places it.
#pragma once

#include <string>
#include <vector>

#include "meshes.hpp"

namespace athletics::render {

struct SegmentAsset {
  std::string name;       // the body's name in the sim cache
  std::string meshPath;   // absolute
  D3 originInModel{};     // body frame origin, model frame, m: the joint position, or for the
                          // root the mesh's centre of mass (the sim stage's free-joint frame)
  RenderMesh mesh;        // vertices in the body frame: v_model − originInModel
};

struct ModelAsset {
  std::string name;
  std::string yamlPath;   // absolute
  std::vector<SegmentAsset> segments;  // file order, root first
};

// Reads model.yaml and every segment mesh. Throws InputError naming the file that is missing,
// unreadable or malformed.
ModelAsset loadModelAsset(const std::string& projectRoot, const std::string& modelName);

}  // namespace athletics::render
