// Tessellations of the unit shapes (box, cylinder, sphere, cone) and of a torus.
#pragma once

#include "graphics/render/Scene.h"

namespace spacearm::graphics::render {

TriangleMesh makeUnitBox();                   // [-1,1]^3, flat faces
TriangleMesh makeUnitCylinder(int segments);  // radius 1, y in [-1,1], with caps
TriangleMesh makeUnitSphere(int stacks, int slices);
TriangleMesh makeUnitCone(int segments);  // base radius 1 at y = 0, apex at y = 1, with base
TriangleMesh makeTorus(double torusRadius, double tubeRadius, int rings, int sides);  // axis z

// Levels of detail of the curved unit shapes: 12, 16, 24, 40, 64 and 96 segments around. The
// coarse two are for the links and joints of a report's frames (a few device pixels across),
// where every finer triangle is one more for llvmpipe to set up and no pixel changes.
constexpr int kMeshLevels = 6;
int meshSegments(int level);
// The coarsest level whose silhouette stays within a quarter pixel of the true circle for a
// radius of radiusPx pixels.
int meshLevelForRadius(double radiusPx);

// The mesh of a unit shape at a level of detail (shared, built once; a box has one level).
const TriangleMesh& unitMesh(Shape shape, int level = kMeshLevels - 1);

}  // namespace spacearm::graphics::render
