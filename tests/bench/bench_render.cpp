// Render benchmarks (figures recorded in BENCHMARKS.md, "## Render"):
//   1. rays/s of raw rtcIntersect1 / rtcOccluded1 against our integrator on the same scene:
//      the woman model instanced 8 times (≥ 100k triangles) on the floor, 1 and 2 threads;
//   2. one frame of a shot at its own settings (default: shots/stand.yaml at 1280×720, 16 spp)
//      from a synthetic standing pose, 1 and 2 threads.
// usage: bench_render [SHOT.yaml]
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "athletics/render.hpp"
#include "athletics/shot.hpp"
#include "frame_renderer.hpp"
#include "model_asset.hpp"
#include "sampler.hpp"

using namespace athletics;
using namespace athletics::render;

namespace {

double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Primary rays from the camera in a fixed random pattern, then one shadow ray toward the sun
// from each hit: the raw cost of Embree traversal with nothing else done per ray.
double rawRaysPerSecond(const Scene& scene, const CameraPose& pose, int threads, bool occlusion) {
  const int width = 640, height = 360, count = width * height * 4;
  const Lens lens(pose, width, height);
  tbb::task_arena arena(threads);
  const auto start = std::chrono::steady_clock::now();
  tbb::combinable<long> hits([] { return 0L; });
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, count, 4096), [&](const tbb::blocked_range<int>& r) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      for (int i = r.begin(); i < r.end(); ++i) {
        const uint64_t h = mix64(uint64_t(i));
        V3 o, d;
        lens.ray(float(toUnit(h) * width), float(toUnit(mix64(h)) * height), 0.5f, 0.5f, o, d);
        if (occlusion) {
          RTCRay ray{o.x, o.y, o.z, 0, d.x, d.y, d.z, 0, 1e30f, ~0u, 0, 0};
          rtcOccluded1(scene.top(), &context, &ray);
          hits.local() += ray.tfar < 0;
        } else {
          RTCRayHit rh{};
          rh.ray = RTCRay{o.x, o.y, o.z, 0, d.x, d.y, d.z, 0, 1e30f, ~0u, 0, 0};
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(scene.top(), &context, &rh);
          hits.local() += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
      }
    });
  });
  return count / seconds(start);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = ATHLETICS_SOURCE_DIR;
  const std::string shotPath = argc > 1 ? argv[1] : root + "/shots/stand.yaml";

  // 1. Same scene, raw Embree vs the integrator.
  Scene scene;
  const ModelAsset woman = loadModelAsset(root, "woman");
  scene.addObject(SceneObject{"ground", scene.addPrototype(loadRenderMesh(root + "/assets/props/floor/floor.obj")), 0, {}, {}});
  std::vector<int> prototypes;
  for (const SegmentAsset& s : woman.segments) prototypes.push_back(scene.addPrototype(s.mesh));
  for (int copy = 0; copy < 8; ++copy)
    for (size_t s = 0; s < woman.segments.size(); ++s) {
      Rigid pose;
      pose.translation = woman.segments[s].originInModel;
      pose.translation[0] += 0.8 * (copy % 4) - 1.2;
      pose.translation[1] += 1.0 * (copy / 4) - 0.5;
      scene.addObject(SceneObject{"w", prototypes[s], 0, pose, pose});
    }
  scene.commit();
  CameraPose pose;
  pose.position = {5, -3, 1.6};
  pose.target = {0, 0, 0.9};
  pose.fovRad = 0.6;
  const std::vector<Material> materials{Material{"grey", {0.5f, 0.5f, 0.5f}, 0.04f, 0.4f}};
  Light sun;
  Light sky;
  sky.type = "sky";
  sky.intensity = 0.5;
  const LightSet lights({sun, sky});
  std::printf("scene: %zu triangles placed (%zu prototypes, %zu instances)\n", scene.triangleCount(),
              scene.prototypes().size(), scene.objects().size());
  for (int threads : {1, 2}) {
    const double intersect = rawRaysPerSecond(scene, pose, threads, false);
    const double occluded = rawRaysPerSecond(scene, pose, threads, true);
    ImageRequest request;
    request.width = 640;
    request.height = 360;
    request.threads = threads;
    request.integrator.samplesPerPixel = 4;
    FrameImage image;
    const auto start = std::chrono::steady_clock::now();
    const uint64_t rays = renderImage(scene, lights, materials, pose, request, image);
    const double wall = seconds(start);
    std::printf("%d thread(s): raw rtcIntersect1 %.2f Mrays/s, raw rtcOccluded1 %.2f Mrays/s, integrator %.2f Mrays/s "
                "(%.2f s for 640x360 at 4 spp, %.1f rays/sample)\n",
                threads, intersect / 1e6, occluded / 1e6, rays / wall / 1e6, wall,
                double(rays) / (640.0 * 360 * 4));
  }

  // 2. A frame of the shot at its own settings, the woman in her reference pose.
  const Shot shot = loadShot(shotPath, root);
  Scene frameScene;
  frameScene.addObject(SceneObject{"ground", frameScene.addPrototype(loadRenderMesh(root + "/assets/props/floor/floor.obj")), 0, {}, {}});
  for (const SegmentAsset& s : woman.segments) {
    Rigid p;
    p.translation = s.originInModel;
    frameScene.addObject(SceneObject{s.name, frameScene.addPrototype(s.mesh), 0, p, p});
  }
  frameScene.commit();
  CameraPose shotPose;
  shotPose.position = shot.camera.position;
  shotPose.target = shot.camera.target;
  shotPose.fovRad = shot.camera.fovDeg * M_PI / 180;
  const LightSet shotLights(shot.lights);
  for (int threads : {1, 2}) {
    ImageRequest request;
    request.width = shot.render.width;
    request.height = shot.render.height;
    request.threads = threads;
    request.integrator.samplesPerPixel = shot.render.samplesPerPixel;
    request.integrator.maxBounces = shot.render.maxBounces;
    FrameImage image;
    const auto start = std::chrono::steady_clock::now();
    const uint64_t rays = renderImage(frameScene, shotLights, materials, shotPose, request, image);
    const double wall = seconds(start);
    std::printf("%s frame %dx%d, %d spp, %d bounce(s), %d thread(s): %.2f s (%.2f Mrays/s)\n", shot.name.c_str(),
                request.width, request.height, request.integrator.samplesPerPixel, request.integrator.maxBounces, threads,
                wall, rays / wall / 1e6);
  }
  return 0;
}
