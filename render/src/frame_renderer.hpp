// Renders one image of a committed scene: 16×16 pixel tiles spread over the cores by TBB.
#pragma once

#include <cstdint>

#include "exr_output.hpp"
#include "integrator.hpp"

namespace athletics::render {

struct ImageRequest {
  int width = 0, height = 0;
  int threads = 0;                // 0 = all cores
  IntegratorSettings integrator;
};

// Fills `image` (resized to the request); returns the number of rays traced.
uint64_t renderImage(const Scene& scene, const LightSet& lights, const std::vector<Material>& materials,
                     const CameraPose& pose, const ImageRequest& request, FrameImage& image);

}  // namespace athletics::render
