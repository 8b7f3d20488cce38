// Mesh files: OBJ and STL (binary and ASCII) through SimTK::PolygonalMesh::loadFile, Collada
// (DAE) through assimp, read from memory so that it opens no other file the DAE names.
#include "graphics/render/MeshFile.h"

#include <Simbody.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>

#include "base/InputFile.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

// One triangle with its flat normal; none when it is degenerate.
void addTriangle(TriangleMesh& m, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                 const Eigen::Vector3d& p2) {
  Eigen::Vector3d nrm = (p1 - p0).cross(p2 - p0);
  if (!(nrm.norm() > 0)) return;
  nrm.normalize();
  for (const Eigen::Vector3d* p : {&p0, &p1, &p2}) {
    m.positions.push_back(p->cast<float>());
    m.normals.push_back(nrm.cast<float>());
    m.indices.push_back(static_cast<std::uint32_t>(m.positions.size() - 1));
  }
}

TriangleMesh readPolygonalMesh(const std::string& path) {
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
    for (int k = 1; k + 1 < n; ++k) addTriangle(m, at(f, 0), at(f, k), at(f, k + 1));
  }
  return m;
}

TriangleMesh readCollada(const std::string& path) {
  std::string bytes;
  try {
    bytes = base::readInputFile(path, kMeshFileCap);
  } catch (const base::InputFileError& e) {
    throw RenderError(e.what());
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Every node's transform (and the file's unit) applied to its vertices: one mesh frame.
  const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices |
                         aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, "dae");
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw RenderError(path + ": cannot be read as a Collada mesh: " + importer.GetErrorString());
  TriangleMesh m;
  auto at = [](const aiVector3D& v) { return Eigen::Vector3d(v.x, v.y, v.z); };
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh& mesh = *scene->mMeshes[i];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines: no surface
      addTriangle(m, at(mesh.mVertices[face.mIndices[0]]), at(mesh.mVertices[face.mIndices[1]]),
                  at(mesh.mVertices[face.mIndices[2]]));
    }
  }
  return m;
}

}  // namespace

TriangleMesh readMeshFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".obj" && ext != ".stl" && ext != ".stla" && ext != ".dae")
    throw RenderError(path + ": mesh files of kind \"" + ext +
                      "\" are not read (only .obj, .stl, .dae)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw RenderError(path + ": no such file");
  TriangleMesh m;
  if (ext == ".dae") {
    m = readCollada(path);
  } else {
    try {
      base::checkInputFile(path, kMeshFileCap);
    } catch (const base::InputFileError& e) {
      throw RenderError(e.what());
    }
    m = readPolygonalMesh(path);
  }
  if (m.indices.empty()) throw RenderError(path + ": the mesh has no face");
  return m;
}

}  // namespace spacearm::graphics::render
