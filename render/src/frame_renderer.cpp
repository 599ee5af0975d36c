#include "frame_renderer.hpp"

#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace athletics::render {

uint64_t renderImage(const Scene& scene, const LightSet& lights, const std::vector<Material>& materials,
                     const CameraPose& pose, const ImageRequest& request, FrameImage& image) {
  constexpr int kTile = 16;
  image.resize(request.width, request.height);
  const Lens lens(pose, request.width, request.height);
  const Integrator integrator(scene, lights, materials, lens, request.integrator);
  tbb::combinable<uint64_t> rays([] { return uint64_t(0); });
  tbb::task_arena arena(request.threads > 0 ? request.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range2d<int>(0, request.height, kTile, 0, request.width, kTile),
                      [&](const tbb::blocked_range2d<int>& tile) {
                        uint64_t& count = rays.local();
                        for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
                          for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
                            const PixelResult p = integrator.pixel(x, y);
                            const size_t i = size_t(y) * size_t(request.width) + size_t(x);
                            image.rgba[4 * i] = p.rgb.x;
                            image.rgba[4 * i + 1] = p.rgb.y;
                            image.rgba[4 * i + 2] = p.rgb.z;
                            image.rgba[4 * i + 3] = p.alpha;
                            image.depth[i] = p.depth;
                            for (int k = 0; k < 3; ++k) {
                              image.normal[3 * i + k] = p.normal[k];
                              image.position[3 * i + k] = p.position[k];
                            }
                            image.id[i] = float(p.id);
                            count += p.rays;
                          }
                      });
  });
  return rays.combine([](uint64_t a, uint64_t b) { return a + b; });
}

}  // namespace athletics::render
