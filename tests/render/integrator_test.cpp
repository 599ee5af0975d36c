// The analytic check of the integrator: a Lambertian sphere lit by one directional light, no
// sky, direct lighting only. Its radiance must be albedo/π · E · cosθ (θ between the normal
// and the light) within 1% away from the silhouette and the terminator.
#include "integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "frame_renderer.hpp"

namespace athletics::render {
namespace {

// A latitude–longitude sphere, counter-clockwise from outside.
TriangleMesh sphere(double radius, int rings, int segments) {
  TriangleMesh mesh;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = M_PI * i / rings, phi = 2 * M_PI * j / segments;
      mesh.vertices.push_back({radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                               radius * std::cos(theta)});
    }
  auto at = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i + 1 < rings) mesh.triangles.push_back({at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
    }
  return mesh;
}

TEST(Integrator, LambertianSphereUnderOneSunMatchesAlbedoOverPiTimesIrradianceTimesCosine) {
  const D3 centre{0.3, -0.2, 1.0};
  const double radius = 0.8;
  Scene scene;
  const int prototype = scene.addPrototype(buildRenderMesh(sphere(radius, 192, 384), {0, 0, 0}, "sphere"));
  Rigid placement;
  placement.translation = centre;
  scene.addObject(SceneObject{"sphere", prototype, 1, placement, placement});
  scene.commit();

  Light sun;
  sun.direction = {-0.4, 0.5, -0.7};
  sun.intensity = 2.5;   // E, W/m² at normal incidence
  sun.angleDeg = 0;      // a true directional light
  const LightSet lights({sun});
  const Material grey{"grey", {0.6f, 0.45f, 0.3f}, 0.0f, 0.5f};
  const std::vector<Material> materials{Material{}, grey};

  CameraPose pose;
  pose.position = {4, -3, 2};
  pose.target = centre;
  pose.fovRad = 30 * M_PI / 180;
  ImageRequest request;
  request.width = request.height = 256;  // fine pixels: the radiance gradient across one is small
  request.integrator.samplesPerPixel = 64;
  request.integrator.maxBounces = 0;
  FrameImage image;
  renderImage(scene, lights, materials, pose, request, image);

  const V3 toSun = -normalize(toV3(sun.direction));
  const Lens lens(pose, request.width, request.height);
  int checked = 0;
  double worst = 0;
  for (int y = 1; y + 1 < image.height; ++y)
    for (int x = 1; x + 1 < image.width; ++x) {
      // Away from the silhouette: every sample of the pixel and its neighbours saw the sphere.
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const size_t k = size_t(y + dy) * image.width + x + dx;
          inside = inside && image.id[k] == 1 && image.rgba[4 * k + 3] == 1;
        }
      if (!inside) continue;
      const size_t i = size_t(y) * image.width + x;
      // Where the pixel centre's ray meets the (exact) sphere: the P channel is the first
      // jittered sample's hit, up to a pixel off the centre the filtered mean belongs to.
      V3 o, d;
      lens.ray(float(x) + 0.5f, float(y) + 0.5f, 0.5f, 0.5f, o, d);
      const V3 oc = o - toV3(centre);
      const float half = dot(oc, d), disc = half * half - (dot(oc, oc) - float(radius * radius));
      if (disc <= 0) continue;
      const V3 p = o + d * (-half - std::sqrt(disc));
      const float cosTheta = dot(normalize(p - toV3(centre)), toSun);
      // Away from the terminator, where a facet's flat geometry shadows samples its smooth
      // shading normal calls lit (the "shadow terminator" of tessellated curves).
      if (cosTheta < 0.3f) continue;
      for (int c = 0; c < 3; ++c) {
        const double expected = grey.albedo[c] / M_PI * sun.intensity * cosTheta;
        const double relative = std::abs(image.rgba[4 * i + c] - expected) / expected;
        worst = std::max(worst, relative);
        EXPECT_LT(relative, 0.01) << "pixel " << x << "," << y << " channel " << c << " cos " << cosTheta;
      }
      ++checked;
    }
  EXPECT_GT(checked, 1000);
  std::printf("checked %d pixels, worst relative error %.4f%%\n", checked, 100 * worst);
}

TEST(Integrator, BrdfIsAlbedoOverPiWithoutTheGlossyLayer) {
  const Material m{"m", {0.2f, 0.4f, 0.8f}, 0, 0.5f};
  const V3 f = evaluateBrdf(m, {0, 0, 1}, normalize(V3{0.3f, 0.1f, 1}), normalize(V3{-0.5f, 0.2f, 1}));
  EXPECT_NEAR(f.x, 0.2 / M_PI, 1e-7);
  EXPECT_NEAR(f.z, 0.8 / M_PI, 1e-7);
}

TEST(Integrator, GlossySamplingStaysAboveTheSurfaceAndIsBounded) {
  const Material m{"m", {0.5f, 0.5f, 0.5f}, 0.04f, 0.3f};
  const V3 n{0, 0, 1}, wo = normalize(V3{0.4f, 0, 1});
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      V3 wi;
      const float w = sampleGlossy(m, n, wo, (i + 0.5f) / 64, (j + 0.5f) / 64, wi);
      if (w == 0) continue;
      EXPECT_GT(dot(wi, n), 0);
      EXPECT_LE(w, 1.01f);  // a passive lobe reflects at most what arrives
    }
}

}  // namespace
}  // namespace athletics::render
