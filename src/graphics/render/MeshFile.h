// A triangle mesh read from a file: Wavefront OBJ and STL through Simbody's PolygonalMesh,
// Collada (DAE) through assimp.
#pragma once

#include <cstddef>
#include <string>

#include "graphics/render/Scene.h"

namespace spacearm::graphics::render {

// The largest mesh file read (a URDF's visuals are hostile input like the URDF): 64 MiB.
inline constexpr std::size_t kMeshFileCap = std::size_t{64} << 20;

// The file's faces, fanned into triangles with flat normals. Throws RenderError naming the file
// when it cannot be read, is larger than kMeshFileCap, is of another kind (only .obj, .stl,
// .stla and .dae), or has no face. A DAE's node transforms and its <unit> are applied; its
// <up_axis> is not (the mesh is taken in its link's frame as written, as ROS's viewers take it).
TriangleMesh readMeshFile(const std::string& path);

}  // namespace spacearm::graphics::render
