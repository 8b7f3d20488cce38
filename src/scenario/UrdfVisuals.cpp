// URDF <visual> -> model::Visual: the primitive's size and the visual's pose in the root frame.
#include "scenario/UrdfVisuals.h"

#include <filesystem>

namespace spacearm::scenario {

namespace {

Eigen::Isometry3d pose(const urdf::Pose& p) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  x.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return x;
}

std::string meshPath(const std::string& name, const std::string& source_name) {
  std::string file = name;
  if (file.rfind("file://", 0) == 0) file.erase(0, 7);
  if (file.rfind("package://", 0) == 0 || file.empty()) return file;
  const std::filesystem::path path(file);
  if (path.is_absolute()) return file;
  return (std::filesystem::path(source_name).parent_path() / path).lexically_normal().string();
}

}  // namespace

std::vector<model::Visual> urdfVisuals(const urdf::Link& link, const Eigen::Isometry3d& link_frame,
                                       const std::string& source_name) {
  std::vector<urdf::VisualSharedPtr> all = link.visual_array;
  if (all.empty() && link.visual) all.push_back(link.visual);
  std::vector<model::Visual> out;
  for (const urdf::VisualSharedPtr& v : all) {
    if (!v || !v->geometry) continue;
    model::Visual m;
    m.pose = link_frame * pose(v->origin);
    switch (v->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*v->geometry);
        m.shape = model::Visual::Shape::Box;
        m.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
        m.shape = model::Visual::Shape::Cylinder;
        m.size = Eigen::Vector3d(c.radius, c.radius, c.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*v->geometry);
        m.shape = model::Visual::Shape::Sphere;
        m.size = Eigen::Vector3d::Constant(s.radius);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& s = static_cast<const urdf::Mesh&>(*v->geometry);
        m.shape = model::Visual::Shape::Mesh;
        m.size = Eigen::Vector3d(s.scale.x, s.scale.y, s.scale.z);
        m.mesh_file = meshPath(s.filename, source_name);
        break;
      }
      default:
        continue;
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace spacearm::scenario
