// The unit meshes are closed, wound counter-clockwise from outside, with outward normals.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "graphics/render/Meshes.h"

using namespace spacearm::graphics::render;

namespace {

double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    const Eigen::Vector3d a = m.positions[m.indices[i]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[i + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[i + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6;
  }
  return v;
}

// Every triangle's geometric normal agrees with its vertex normals.
int misorientedTriangles(const TriangleMesh& m) {
  int bad = 0;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    const Eigen::Vector3f a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
                          c = m.positions[m.indices[i + 2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    if (n.norm() < 1e-9f) continue;
    for (int k = 0; k < 3; ++k) {
      if (n.dot(m.normals[m.indices[i + k]]) <= 0) ++bad;
    }
  }
  return bad;
}

// Watertight: with vertices merged by position, every undirected edge of a non-degenerate
// triangle is used exactly twice, once in each direction. Returns the number of bad edges.
int openEdges(const TriangleMesh& m) {
  std::map<std::array<long, 3>, int> ids;
  auto id = [&](const Eigen::Vector3f& p) {
    const std::array<long, 3> k{std::lround(p.x() * 1e5), std::lround(p.y() * 1e5),
                                std::lround(p.z() * 1e5)};
    return ids.emplace(k, static_cast<int>(ids.size())).first->second;
  };
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    const int v[3] = {id(m.positions[m.indices[i]]), id(m.positions[m.indices[i + 1]]),
                      id(m.positions[m.indices[i + 2]])};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    for (int k = 0; k < 3; ++k) ++directed[{v[k], v[(k + 1) % 3]}];
  }
  int bad = 0;
  for (const auto& [edge, n] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (n != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  return bad;
}

}  // namespace

TEST(Meshes, UnitShapesAreWatertightAtEveryLevel) {
  EXPECT_EQ(openEdges(unitMesh(Shape::Box)), 0);
  for (Shape shape : {Shape::Cylinder, Shape::Sphere, Shape::Cone}) {
    for (int level = 0; level < kMeshLevels; ++level) {
      EXPECT_EQ(openEdges(unitMesh(shape, level)), 0)
          << static_cast<int>(shape) << " level " << level;
      EXPECT_EQ(misorientedTriangles(unitMesh(shape, level)), 0);
    }
  }
  EXPECT_EQ(openEdges(makeTorus(1.0, 0.2, 32, 16)), 0);
}

TEST(Meshes, LevelOfDetailKeepsTheSilhouetteWithinAQuarterPixel) {
  EXPECT_EQ(meshLevelForRadius(5), 0);
  for (double r : {5.0, 10.0, 20.0, 30.0, 100.0, 250.0}) {
    const int level = meshLevelForRadius(r);
    EXPECT_LE(r * (1 - std::cos(3.14159265358979 / meshSegments(level))), 0.25) << r;
    if (level > 0) {
      EXPECT_GT(r * (1 - std::cos(3.14159265358979 / meshSegments(level - 1))), 0.25) << r;
    }
  }
  EXPECT_EQ(meshLevelForRadius(1e6), kMeshLevels - 1);
}

TEST(Meshes, UnitShapesHaveTheirVolumesAndOutwardNormals) {
  const double pi = 3.14159265358979;
  struct Case {
    Shape shape;
    double volume;
  } cases[] = {{Shape::Box, 8.0},
               {Shape::Cylinder, 2 * pi},
               {Shape::Sphere, 4.0 / 3 * pi},
               {Shape::Cone, pi / 3}};
  for (const Case& c : cases) {
    const TriangleMesh& m = unitMesh(c.shape);
    EXPECT_EQ(m.positions.size(), m.normals.size());
    EXPECT_NEAR(signedVolume(m), c.volume, 0.01 * c.volume) << static_cast<int>(c.shape);
    EXPECT_EQ(misorientedTriangles(m), 0) << static_cast<int>(c.shape);
  }
}

TEST(Meshes, TorusVolume) {
  const TriangleMesh m = makeTorus(1.0, 0.2, 96, 48);
  const double pi = 3.14159265358979;
  const double v = 2 * pi * pi * 1.0 * 0.2 * 0.2;
  EXPECT_NEAR(signedVolume(m), v, 0.01 * v);
  EXPECT_EQ(misorientedTriangles(m), 0);
}
