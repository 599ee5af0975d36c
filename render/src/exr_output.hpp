// One frame as an OpenEXR file: a single part, ZIP compressed, channels
//   R G B A (half)  Z (float, m along the camera axis)  N.X N.Y N.Z (float, world normal)
//   P.X P.Y P.Z (float, world position, m)  id (float holding an integer, 0 = nothing)
// and string/number attributes under "athletics/" (docs/render.md).
#pragma once

#include <string>
#include <vector>

#include "render_math.hpp"

namespace athletics::render {

struct FrameImage {
  int width = 0, height = 0;
  std::vector<float> rgba;       // [h*w*4] linear
  std::vector<float> depth;      // [h*w]
  std::vector<float> normal;     // [h*w*3]
  std::vector<float> position;   // [h*w*3]
  std::vector<float> id;         // [h*w]
  void resize(int w, int h);
};

struct FrameInfo {
  std::string shot;
  int frame = 0;
  double time = 0;               // s from the start of the shot
  int samplesPerPixel = 0;
  double renderSeconds = 0;
  D3 cameraPosition{}, cameraTarget{};
  double fovDeg = 0;
  std::string idTable;           // one "ID NAME" line per object; 0 = nothing
  std::string inputHash;         // hex SHA-256 of the frame's inputs
  std::string inputManifest;     // the Hasher's manifest: which part is which digest
};

// Writes beside `path` then renames, so a frame is complete or absent. Throws RunError.
// `threads` > 1 compresses scanline blocks in parallel (OpenEXR's own pool); bytes are the same.
void writeFrameExr(const std::string& path, const FrameImage& image, const FrameInfo& info, int threads = 1);

// Reads a frame written by writeFrameExr. Throws InputError if it is not one.
FrameImage readFrameExr(const std::string& path, FrameInfo* info = nullptr);

// The input hash recorded in an existing frame; false if the file is missing or unreadable.
bool readFrameInputHash(const std::string& path, std::string& hash);

}  // namespace athletics::render
