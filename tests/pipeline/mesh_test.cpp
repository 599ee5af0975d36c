// Tests of pipeline/src/mesh.cpp: mass properties against closed forms, the closed/oriented
// check, OBJ round trip and loader errors.
#include "athletics/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "athletics/errors.hpp"

namespace athletics {
namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 rotation(double rx, double ry, double rz) {
  auto mul = [](const Mat3& a, const Mat3& b) {
    Mat3 c{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
    return c;
  };
  const Mat3 x{{{1, 0, 0}, {0, std::cos(rx), -std::sin(rx)}, {0, std::sin(rx), std::cos(rx)}}};
  const Mat3 y{{{std::cos(ry), 0, std::sin(ry)}, {0, 1, 0}, {-std::sin(ry), 0, std::cos(ry)}}};
  const Mat3 z{{{std::cos(rz), -std::sin(rz), 0}, {std::sin(rz), std::cos(rz), 0}, {0, 0, 1}}};
  return mul(z, mul(y, x));
}

void transform(TriangleMesh& mesh, const Mat3& r, const std::array<double, 3>& t) {
  for (auto& v : mesh.vertices) {
    std::array<double, 3> p{};
    for (int i = 0; i < 3; ++i) p[i] = r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2] + t[i];
    v = p;
  }
}

// Axis-aligned box centred on the origin, half sizes h, outward counter-clockwise faces.
TriangleMesh box(const std::array<double, 3>& h) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({(i & 1 ? 1 : -1) * h[0], (i & 2 ? 1 : -1) * h[1], (i & 4 ? 1 : -1) * h[2]});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh uvSphere(double r, int rings, int segments) {
  TriangleMesh m;
  m.vertices.push_back({0, 0, -r});
  for (int i = 1; i < rings; ++i) {
    const double theta = M_PI * i / rings - M_PI / 2;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      m.vertices.push_back({r * std::cos(theta) * std::cos(phi), r * std::cos(theta) * std::sin(phi),
                            r * std::sin(theta)});
    }
  }
  const int top = int(m.vertices.size());
  m.vertices.push_back({0, 0, r});
  auto at = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.triangles.push_back({0, at(1, j + 1), at(1, j)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (int j = 0; j < segments; ++j)
    m.triangles.push_back({top, at(rings - 1, j), at(rings - 1, j + 1)});
  return m;
}

TriangleMesh cylinder(double r, double h, int segments) {
  TriangleMesh m;
  m.vertices.push_back({0, 0, -h / 2});
  m.vertices.push_back({0, 0, h / 2});
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      m.vertices.push_back({r * std::cos(phi), r * std::sin(phi), k ? h / 2 : -h / 2});
    }
  auto at = [&](int k, int j) { return 2 + k * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    m.triangles.push_back({0, at(0, j + 1), at(0, j)});
    m.triangles.push_back({1, at(1, j), at(1, j + 1)});
    m.triangles.push_back({at(0, j), at(0, j + 1), at(1, j + 1)});
    m.triangles.push_back({at(0, j), at(1, j + 1), at(1, j)});
  }
  return m;
}

// Relative comparison of every inertia component against the scale of the tensor.
void expectInertiaNear(const std::array<double, 9>& actual, const Mat3& expected, double tol) {
  double scale = 0;
  for (int i = 0; i < 3; ++i) scale = std::max(scale, std::abs(expected[i][i]));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(actual[3 * i + j], expected[i][j], tol * scale) << "component " << i << j;
}

TEST(mesh_MassProperties, RotatedOffsetBoxMatchesClosedForm) {
  const std::array<double, 3> h{0.3, 0.2, 0.05};
  const double density = 1070;
  TriangleMesh mesh = box(h);
  const Mat3 r = rotation(0.4, -0.7, 1.1);
  const std::array<double, 3> t{1.5, -2.0, 0.75};
  transform(mesh, r, t);
  ASSERT_EQ(checkClosedAndOriented(mesh), "");
  const MassProperties p = computeMassProperties(mesh, density);

  const double volume = 8 * h[0] * h[1] * h[2];
  const double mass = density * volume;
  EXPECT_NEAR(p.volume, volume, 1e-6 * volume);
  EXPECT_NEAR(p.mass, mass, 1e-6 * mass);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.centerOfMass[i], t[i], 1e-6 * std::abs(t[i]));
  // Principal inertia of a box (full sizes 2h) rotated into the mesh frame: R diag R^T.
  const double d[3] = {mass / 3 * (h[1] * h[1] + h[2] * h[2]), mass / 3 * (h[0] * h[0] + h[2] * h[2]),
                       mass / 3 * (h[0] * h[0] + h[1] * h[1])};
  Mat3 expected{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) expected[i][j] += r[i][k] * d[k] * r[j][k];
  // The rotation gives products of inertia that are far from zero.
  EXPECT_GT(std::abs(expected[0][1]), 0.05 * expected[0][0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(p.inertiaAboutCom[3 * i + j], expected[i][j], 1e-6 * std::abs(expected[i][j]))
          << "component " << i << j;
}

TEST(mesh_MassProperties, AxisAlignedBoxHasDiagonalInertia) {
  const TriangleMesh mesh = box({0.5, 0.25, 0.1});
  const MassProperties p = computeMassProperties(mesh, 1000);
  const double m = 1000 * 1.0 * 0.5 * 0.2;
  EXPECT_NEAR(p.mass, m, 1e-9 * m);
  EXPECT_NEAR(p.inertiaAboutCom[0], m / 12 * (0.25 + 0.04), 1e-9);
  EXPECT_NEAR(p.inertiaAboutCom[4], m / 12 * (1.0 + 0.04), 1e-9);
  EXPECT_NEAR(p.inertiaAboutCom[8], m / 12 * (1.0 + 0.25), 1e-9);
  EXPECT_NEAR(p.inertiaAboutCom[1], 0, 1e-12);
  EXPECT_NEAR(p.inertiaAboutCom[5], 0, 1e-12);
}

TEST(mesh_MassProperties, FineSphereMatchesClosedForm) {
  const double r = 0.12, density = 1110;
  TriangleMesh mesh = uvSphere(r, 256, 512);
  transform(mesh, rotation(0, 0, 0), {0.3, 0.1, 1.7});
  ASSERT_EQ(checkClosedAndOriented(mesh), "");
  const MassProperties p = computeMassProperties(mesh, density);
  const double mass = density * 4.0 / 3.0 * M_PI * r * r * r;
  const double inertia = 0.4 * mass * r * r;
  EXPECT_NEAR(p.mass, mass, 1e-3 * mass);
  EXPECT_NEAR(p.centerOfMass[0], 0.3, 1e-3 * 0.3);
  EXPECT_NEAR(p.centerOfMass[1], 0.1, 1e-3 * 0.1);
  EXPECT_NEAR(p.centerOfMass[2], 1.7, 1e-3 * 1.7);
  expectInertiaNear(p.inertiaAboutCom, Mat3{{{inertia, 0, 0}, {0, inertia, 0}, {0, 0, inertia}}},
                    1e-3);
}

TEST(mesh_MassProperties, FineTiltedCylinderMatchesClosedForm) {
  const double r = 0.06, h = 0.4, density = 1050;
  TriangleMesh mesh = cylinder(r, h, 1024);
  const Mat3 rot = rotation(0.3, 0.5, 0);
  transform(mesh, rot, {-0.2, 0.4, 0.9});
  ASSERT_EQ(checkClosedAndOriented(mesh), "");
  const MassProperties p = computeMassProperties(mesh, density);
  const double mass = density * M_PI * r * r * h;
  EXPECT_NEAR(p.mass, mass, 1e-3 * mass);
  EXPECT_NEAR(p.centerOfMass[0], -0.2, 1e-3 * 0.2);
  EXPECT_NEAR(p.centerOfMass[1], 0.4, 1e-3 * 0.4);
  EXPECT_NEAR(p.centerOfMass[2], 0.9, 1e-3 * 0.9);
  const double d[3] = {mass * (3 * r * r + h * h) / 12, mass * (3 * r * r + h * h) / 12,
                       mass * r * r / 2};
  Mat3 expected{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) expected[i][j] += rot[i][k] * d[k] * rot[j][k];
  expectInertiaNear(p.inertiaAboutCom, expected, 1e-3);
}

TEST(mesh_MassProperties, InvertedMeshIsRejected) {
  TriangleMesh mesh = box({0.1, 0.1, 0.1});
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  EXPECT_THROW(computeMassProperties(mesh, 1000), InputError);
}

TEST(mesh_ClosedAndOriented, OpenMeshIsDetected) {
  TriangleMesh mesh = uvSphere(0.1, 8, 12);
  mesh.triangles.pop_back();
  const std::string problem = checkClosedAndOriented(mesh);
  EXPECT_NE(problem.find("open"), std::string::npos) << problem;
}

TEST(mesh_ClosedAndOriented, FlippedTriangleIsDetected) {
  TriangleMesh mesh = box({0.1, 0.1, 0.1});
  std::swap(mesh.triangles[3][1], mesh.triangles[3][2]);
  EXPECT_NE(checkClosedAndOriented(mesh), "");
}

TEST(mesh_ClosedAndOriented, EmptyMeshIsAProblem) { EXPECT_NE(checkClosedAndOriented({}), ""); }

std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("athletics_mesh_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(mesh_Obj, RoundTripKeepsGeometryAndBytesAreDeterministic) {
  const auto dir = scratchDir("roundtrip");
  TriangleMesh mesh = uvSphere(0.1, 24, 32);
  transform(mesh, rotation(0.2, 0.1, 0.3), {0.5, -0.25, 1.0});
  const auto path = (dir / "sphere.obj").string();
  writeObj(path, mesh, "test sphere\nsecond line");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const std::string first = slurp(path);
  writeObj(path, mesh, "test sphere\nsecond line");
  EXPECT_EQ(slurp(path), first);
  EXPECT_EQ(first.rfind("# test sphere\n# second line\n", 0), 0u);

  const TriangleMesh loaded = loadTriangleMesh(path);
  ASSERT_EQ(loaded.vertices.size(), mesh.vertices.size());
  ASSERT_EQ(loaded.triangles.size(), mesh.triangles.size());
  EXPECT_EQ(checkClosedAndOriented(loaded), "");
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(loaded.vertices[loaded.triangles[t][k]][i],
                    mesh.vertices[mesh.triangles[t][k]][i], 2e-6);
  const MassProperties a = computeMassProperties(mesh, 1000);
  const MassProperties b = computeMassProperties(loaded, 1000);
  EXPECT_NEAR(b.mass, a.mass, 1e-4 * a.mass);
  std::filesystem::remove_all(dir);
}

TEST(mesh_Obj, MissingFileIsInputErrorNamingTheFile) {
  const std::string path = "/nonexistent/dir/missing_mesh.obj";
  try {
    loadTriangleMesh(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_NE(std::string(e.what()).find("missing_mesh.obj"), std::string::npos);
  }
}

TEST(mesh_Obj, FileWithoutTrianglesIsInputError) {
  const auto dir = scratchDir("empty");
  const auto path = (dir / "points.obj").string();
  {
    std::ofstream out(path);
    out << "# only points and a line\nv 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n";
  }
  EXPECT_THROW(loadTriangleMesh(path), InputError);
  const auto garbage = (dir / "garbage.obj").string();
  {
    std::ofstream out(garbage);
    out << "this is not a mesh\n";
  }
  EXPECT_THROW(loadTriangleMesh(garbage), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace athletics
