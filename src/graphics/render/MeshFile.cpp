// Mesh files through SimTK::PolygonalMesh::loadFile, which reads OBJ, STL (binary and ASCII) and
// VTP; the ones a URDF names are OBJ and STL (DAE is not read).
#include "graphics/render/MeshFile.h"

#include <Simbody.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

TriangleMesh readMeshFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".obj" && ext != ".stl" && ext != ".stla")
    throw RenderError(path + ": mesh files of kind \"" + ext + "\" are not read (only .obj, .stl)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw RenderError(path + ": no such file");
  SimTK::PolygonalMesh pm;
  try {
    pm.loadFile(path);
  } catch (const std::exception& e) {
    throw RenderError(path + ": cannot be read as a mesh: " + e.what());
  }
  TriangleMesh m;
  auto at = [&](int f, int k) {
    const SimTK::Vec3& v = pm.getVertexPosition(pm.getFaceVertex(f, k));
    return Eigen::Vector3d(v[0], v[1], v[2]);
  };
  for (int f = 0; f < pm.getNumFaces(); ++f) {
    const int n = pm.getNumVerticesForFace(f);
    for (int k = 1; k + 1 < n; ++k) {
      const Eigen::Vector3d p0 = at(f, 0), p1 = at(f, k), p2 = at(f, k + 1);
      Eigen::Vector3d nrm = (p1 - p0).cross(p2 - p0);
      if (!(nrm.norm() > 0)) continue;
      nrm.normalize();
      for (const Eigen::Vector3d* p : {&p0, &p1, &p2}) {
        m.positions.push_back(p->cast<float>());
        m.normals.push_back(nrm.cast<float>());
        m.indices.push_back(static_cast<std::uint32_t>(m.positions.size() - 1));
      }
    }
  }
  if (m.indices.empty()) throw RenderError(path + ": the mesh has no face");
  return m;
}

}  // namespace spacearm::graphics::render
