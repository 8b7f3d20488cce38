// A triangle mesh read from a file (Wavefront OBJ or STL, through Simbody's PolygonalMesh).
#pragma once

#include <string>

#include "graphics/render/Scene.h"

namespace spacearm::graphics::render {

// The file's faces, fanned into triangles with flat normals. Throws RenderError naming the file
// when it cannot be read, is of another kind (only .obj, .stl and .stla), or has no face.
TriangleMesh readMeshFile(const std::string& path);

}  // namespace spacearm::graphics::render
