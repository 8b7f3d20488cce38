// Triangle meshes of the unit shapes, counter-clockwise seen from outside.
#include "graphics/render/Meshes.h"

#include <algorithm>
#include <cmath>

#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

using V3 = Eigen::Vector3f;

std::uint32_t add(TriangleMesh& m, const V3& p, const V3& n) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

void tri(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.push_back(a);
  m.indices.push_back(b);
  m.indices.push_back(c);
}

// A disc of radius 1 in the plane y = h facing +y (up) or -y.
void disc(TriangleMesh& m, int segments, float h, bool up) {
  const V3 n(0, up ? 1.0f : -1.0f, 0);
  const std::uint32_t c = add(m, V3(0, h, 0), n);
  std::vector<std::uint32_t> rim;
  for (int i = 0; i <= segments; ++i) {
    const double a = 2 * EIGEN_PI * i / segments;
    rim.push_back(
        add(m, V3(static_cast<float>(std::cos(a)), h, static_cast<float>(-std::sin(a))), n));
  }
  // Angle a runs counter-clockwise about +y for points (cos a, -sin a) in (x, z).
  for (int i = 0; i < segments; ++i) {
    if (up) {
      tri(m, c, rim[i], rim[i + 1]);
    } else {
      tri(m, c, rim[i + 1], rim[i]);
    }
  }
}

}  // namespace

TriangleMesh makeUnitBox() {
  TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      V3 n = V3::Zero();
      n[axis] = static_cast<float>(sign);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::uint32_t idx[4];
      const float cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        V3 p = n;
        p[u] = cu[k];
        p[v] = cv[k];
        idx[k] = add(m, p, n);
      }
      // (u, v, axis) is right-handed, so u x v = +axis: counter-clockwise for sign > 0.
      if (sign > 0) {
        tri(m, idx[0], idx[1], idx[2]);
        tri(m, idx[0], idx[2], idx[3]);
      } else {
        tri(m, idx[0], idx[2], idx[1]);
        tri(m, idx[0], idx[3], idx[2]);
      }
    }
  }
  return m;
}

TriangleMesh makeUnitCylinder(int segments) {
  TriangleMesh m;
  std::vector<std::uint32_t> lo, hi;
  for (int i = 0; i <= segments; ++i) {
    const double a = 2 * EIGEN_PI * i / segments;
    const float x = static_cast<float>(std::cos(a)), z = static_cast<float>(-std::sin(a));
    const V3 n(x, 0, z);
    lo.push_back(add(m, V3(x, -1, z), n));
    hi.push_back(add(m, V3(x, 1, z), n));
  }
  for (int i = 0; i < segments; ++i) {
    tri(m, lo[i], lo[i + 1], hi[i + 1]);
    tri(m, lo[i], hi[i + 1], hi[i]);
  }
  disc(m, segments, 1.0f, true);
  disc(m, segments, -1.0f, false);
  return m;
}

TriangleMesh makeUnitSphere(int stacks, int slices) {
  TriangleMesh m;
  for (int i = 0; i <= stacks; ++i) {
    const double phi = EIGEN_PI * i / stacks;  // from +y down to -y
    for (int j = 0; j <= slices; ++j) {
      const double th = 2 * EIGEN_PI * j / slices;
      const V3 p(static_cast<float>(std::sin(phi) * std::cos(th)),
                 static_cast<float>(std::cos(phi)),
                 static_cast<float>(-std::sin(phi) * std::sin(th)));
      add(m, p, p);
    }
  }
  const int w = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = i * w + j, b = a + 1, c = a + w, d = c + 1;
      // Row 0 is the +y pole (a = b) and row `stacks` the -y pole (c = d): one triangle there.
      if (i + 1 < stacks) tri(m, a, c, d);
      if (i > 0) tri(m, a, d, b);
    }
  }
  return m;
}

TriangleMesh makeUnitCone(int segments) {
  TriangleMesh m;
  // Side normals: the surface x^2 + z^2 = (1 - y)^2 has normal (cos a, 1, -sin a)/sqrt(2).
  const float k = static_cast<float>(1 / std::sqrt(2.0));
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * EIGEN_PI * i / segments, a1 = 2 * EIGEN_PI * (i + 1) / segments;
    const double am = (a0 + a1) / 2;
    auto rimPoint = [](double a) {
      return V3(static_cast<float>(std::cos(a)), 0, static_cast<float>(-std::sin(a)));
    };
    auto normal = [&](double a) {
      return V3(static_cast<float>(std::cos(a)) * k, k, static_cast<float>(-std::sin(a)) * k);
    };
    const std::uint32_t p0 = add(m, rimPoint(a0), normal(a0));
    const std::uint32_t p1 = add(m, rimPoint(a1), normal(a1));
    const std::uint32_t apex = add(m, V3(0, 1, 0), normal(am));
    tri(m, p0, p1, apex);
  }
  disc(m, segments, 0.0f, false);
  return m;
}

TriangleMesh makeTorus(double torusRadius, double tubeRadius, int rings, int sides) {
  if (torusRadius <= 0 || tubeRadius <= 0 || rings < 3 || sides < 3) {
    throw RenderError("makeTorus: radii must be positive, rings and sides at least 3");
  }
  TriangleMesh m;
  for (int i = 0; i <= rings; ++i) {
    const double u = 2 * EIGEN_PI * i / rings;
    const Eigen::Vector3d c(std::cos(u), std::sin(u), 0);
    for (int j = 0; j <= sides; ++j) {
      const double v = 2 * EIGEN_PI * j / sides;
      const Eigen::Vector3d n = c * std::cos(v) + Eigen::Vector3d::UnitZ() * std::sin(v);
      const Eigen::Vector3d p = c * torusRadius + n * tubeRadius;
      add(m, p.cast<float>(), n.cast<float>());
    }
  }
  const int w = sides + 1;
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      const std::uint32_t a = i * w + j, b = a + 1, c = a + w, d = c + 1;
      tri(m, a, c, d);
      tri(m, a, d, b);
    }
  }
  return m;
}

int meshSegments(int level) {
  static const int segments[kMeshLevels] = {12, 16, 24, 40, 64, 96};
  return segments[std::clamp(level, 0, kMeshLevels - 1)];
}

int meshLevelForRadius(double radiusPx) {
  for (int level = 0; level < kMeshLevels - 1; ++level) {
    const double error = radiusPx * (1 - std::cos(EIGEN_PI / meshSegments(level)));
    if (error <= 0.25) return level;
  }
  return kMeshLevels - 1;
}

const TriangleMesh& unitMesh(Shape shape, int level) {
  struct Levels {
    TriangleMesh cylinder[kMeshLevels], sphere[kMeshLevels], cone[kMeshLevels];
    Levels() {
      for (int i = 0; i < kMeshLevels; ++i) {
        const int n = meshSegments(i);
        cylinder[i] = makeUnitCylinder(n);
        sphere[i] = makeUnitSphere(n / 2, n);
        cone[i] = makeUnitCone(n);
      }
    }
  };
  static const TriangleMesh box = makeUnitBox();
  static const Levels levels;
  const int i = std::clamp(level, 0, kMeshLevels - 1);
  switch (shape) {
    case Shape::Box:
      return box;
    case Shape::Cylinder:
      return levels.cylinder[i];
    case Shape::Sphere:
      return levels.sphere[i];
    case Shape::Cone:
      return levels.cone[i];
    case Shape::Mesh:
      break;
  }
  throw RenderError("unitMesh: Shape::Mesh has no unit mesh");
}

}  // namespace spacearm::graphics::render
