// The replay's data: the frames' own scenes (solids, lines, grid, light, camera) and their poses
// at instants of the run, as the case page's interactive view draws them (docs/replay.md).
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>

#include "base/Base64.h"
#include "report/frames/ArmFramesImpl.h"

namespace spacearm::report {

namespace {

using graphics::render::Scene;
using graphics::render::Shape;
using nlohmann::json;

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json rgb(const graphics::render::Color& c) {
  return json::array(
      {static_cast<double>(c.x()), static_cast<double>(c.y()), static_cast<double>(c.z())});
}

const char* shapeName(Shape s) {
  switch (s) {
    case Shape::Box:
      return "box";
    case Shape::Cylinder:
      return "cylinder";
    case Shape::Sphere:
      return "sphere";
    case Shape::Cone:
      return "cone";
    case Shape::Mesh:
      return "mesh";
  }
  return "box";
}

// The URDF visuals' meshes the replay holds, each once however many solids draw it (the same
// file on several links, on both views), up to kReplayMeshTriangles in all.
struct MeshTable {
  json meshes = json::array();
  std::map<std::string, int> index;  // a mesh's encoded data -> its place in meshes
  std::size_t triangles = 0, left_out = 0, left_out_triangles = 0;

  // The place of the mesh in meshes, or -1 when it would pass the cap (then counted as left out).
  int add(const graphics::render::TriangleMesh& m) {
    std::vector<float> p, n, i;
    for (const Eigen::Vector3f& v : m.positions) p.insert(p.end(), {v.x(), v.y(), v.z()});
    for (const Eigen::Vector3f& v : m.normals) n.insert(n.end(), {v.x(), v.y(), v.z()});
    // float32 holds an index exactly below 2^24, which the cap keeps it under. None when they
    // are 0, 1, 2, ... (a mesh of flat triangles, as readMeshFile makes them).
    bool in_order = true;
    for (std::size_t k = 0; k < m.indices.size(); ++k) {
      i.push_back(static_cast<float>(m.indices[k]));
      in_order = in_order && m.indices[k] == k;
    }
    json one = {{"positions", base::base64Floats(p)}, {"normals", base::base64Floats(n)}};
    if (!in_order) one["indices"] = base::base64Floats(i);
    std::string key = one.dump();
    const auto found = index.find(key);
    if (found != index.end()) return found->second;
    const std::size_t count = m.indices.size() / 3;
    if (triangles + count > kReplayMeshTriangles) {
      ++left_out;
      left_out_triangles += count;
      index.emplace(std::move(key), -1);
      return -1;
    }
    triangles += count;
    meshes.push_back(std::move(one));
    index.emplace(std::move(key), static_cast<int>(meshes.size()) - 1);
    return static_cast<int>(meshes.size()) - 1;
  }

  // What the page says of the meshes it leaves out ("" when none).
  std::string note() const {
    if (left_out == 0) return "";
    return "The replay leaves out " + std::to_string(left_out) + " mesh" +
           (left_out == 1 ? "" : "es") + " of " + std::to_string(left_out_triangles) +
           " triangles (it holds at most " + std::to_string(kReplayMeshTriangles) +
           " in all, to keep the page small); the frames draw them.";
  }
};

// What a view shows that does not move: each solid's shape and colour (a mesh's place in the
// table and whether both its faces are lit), the lines (C0's marker).
json viewJson(const Scene& s, MeshTable& table) {
  json solids = json::array();
  for (const graphics::render::Solid& d : s.solids) {
    solids.push_back({shapeName(d.shape), rgb(d.color), d.opacity, d.ghostGroup});
    if (d.shape == Shape::Mesh)
      solids.back().push_back(
          {{"mesh", d.mesh ? table.add(*d.mesh) : -1}, {"two_sided", d.twoSided}});
  }
  std::vector<float> ends;
  json lines = json::array();
  for (const graphics::render::Segment& g : s.segments) {
    for (int k = 0; k < 3; ++k) ends.push_back(static_cast<float>(g.a[k]));
    for (int k = 0; k < 3; ++k) ends.push_back(static_cast<float>(g.b[k]));
  }
  const graphics::render::Color c =
      s.segments.empty() ? graphics::render::Color::Zero() : s.segments.front().color;
  return {{"solids", solids}, {"lines", base::base64Floats(ends)}, {"line_color", rgb(c)}};
}

json cameraJson(const graphics::render::Camera& c, double aspect) {
  const bool ortho = c.projection == graphics::render::Projection::Orthographic;
  return {{"projection", ortho ? "orthographic" : "perspective"},
          {"eye", vec(c.eye)},
          {"target", vec(c.target)},
          {"up", vec(c.up)},
          {"half_height", c.halfHeight},
          {"fov_y_deg", c.fovYDeg},
          {"near", c.nearPlane},
          {"far", c.farPlane},
          {"aspect", aspect}};
}

json gridJson(const graphics::render::Grid& g) {
  return {{"normal", g.normal},          {"offset", g.offset},    {"spacing", g.spacing},
          {"major_every", g.majorEvery}, {"minor", rgb(g.minor)}, {"major", rgb(g.major)},
          {"axis", rgb(g.axis)}};
}

// A trace column's values at the rows, or an empty array when the trace has no such column.
std::vector<float> columnAt(const sim::Trace& trace, const std::string& name,
                            const std::vector<std::size_t>& rows) {
  std::vector<float> v;
  if (trace.indexOf(name) < 0) return v;
  const std::vector<double>& c = trace.column(name);
  for (std::size_t r : rows) v.push_back(static_cast<float>(c[r]));
  return v;
}

}  // namespace

namespace {

using Poses = std::vector<std::vector<Eigen::Affine3d>>;  // [instant][solid]

// The rigid part of a solid's transform (rotation * scale, then translation): its columns
// normalized, as a rotation, and its translation.
Eigen::Isometry3d rigidPart(const Eigen::Affine3d& a) {
  Eigen::Matrix3d r = a.linear();
  for (int c = 0; c < 3; ++c) r.col(c).normalize();
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.linear() = Eigen::Quaterniond(r).normalized().toRotationMatrix();
  b.translation() = a.translation();
  return b;
}

// Solid j moves with leader i: B_i(t)^-1 T_j(t) is the same at every instant.
bool movesWith(const Poses& at, std::size_t i, std::size_t j, Eigen::Affine3d& relative) {
  relative = rigidPart(at.front()[i]).inverse() * at.front()[j];
  for (const auto& instant : at) {
    const Eigen::Affine3d r = rigidPart(instant[i]).inverse() * instant[j];
    if (!r.matrix().isApprox(relative.matrix(), 1e-6) &&
        (r.matrix() - relative.matrix()).cwiseAbs().maxCoeff() > 1e-7)
      return false;
  }
  return true;
}

// The solids grouped by the body they move with: each solid names its leader and its constant
// transform from the leader's rigid frame; each leader's frame at each instant is its position
// and unit quaternion (x, y, z, w), 7 float32s.
void packPoses(const Poses& at, nlohmann::json& solids, nlohmann::json& view) {
  std::vector<std::size_t> leaders;
  const std::size_t count = at.front().size();
  for (std::size_t j = 0; j < count; ++j) {
    // A mesh's entry [shape, rgb, opacity, ghost, {mesh}] becomes [..., ghost, leader, m, {mesh}].
    json extra = solids[j].size() > 4 ? solids[j][4] : json();
    if (!extra.is_null()) solids[j].erase(4);
    Eigen::Affine3d rel;
    std::size_t k = 0;
    while (k < leaders.size() && !movesWith(at, leaders[k], j, rel)) ++k;
    if (k == leaders.size()) {
      leaders.push_back(j);
      movesWith(at, j, j, rel);
    }
    nlohmann::json m = nlohmann::json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) m.push_back(std::round(rel.matrix()(r, c) * 1e8) / 1e8);
    solids[j].push_back(k);
    solids[j].push_back(m);
    if (!extra.is_null()) solids[j].push_back(std::move(extra));
  }
  std::vector<float> frames;
  for (const auto& instant : at) {
    for (std::size_t i : leaders) {
      const Eigen::Isometry3d b = rigidPart(instant[i]);
      const Eigen::Quaterniond q(b.linear());
      for (int k = 0; k < 3; ++k) frames.push_back(static_cast<float>(b.translation()[k]));
      for (double c : {q.x(), q.y(), q.z(), q.w()}) frames.push_back(static_cast<float>(c));
    }
  }
  view["leaders"] = leaders.size();
  view["poses"] = base::base64Floats(frames);
}

// The vectors of the rows, n values a row.
std::vector<float> rowsOf(const std::vector<Eigen::VectorXd>& v,
                          const std::vector<std::size_t>& rows) {
  std::vector<float> out;
  if (v.empty()) return out;
  for (std::size_t r : rows)
    for (Eigen::Index k = 0; k < v[r].size(); ++k) out.push_back(static_cast<float>(v[r](k)));
  return out;
}

}  // namespace

// A task run's marks as the frames draw them (the path's dashes, the target's X: segment ends),
// their colour, the target and the desired path at the replay's rows.
nlohmann::json ArmFrames::Impl::taskJson(const sim::Trace& trace,
                                         const std::vector<std::size_t>& rows) const {
  auto ends = [](const std::vector<graphics::render::Segment>& segments) {
    std::vector<float> v;
    for (const graphics::render::Segment& g : segments)
      for (const Eigen::Vector3d& p : {g.a, g.b})
        for (int k = 0; k < 3; ++k) v.push_back(static_cast<float>(p[k]));
    return base::base64Floats(v);
  };
  std::vector<float> desired;
  for (std::size_t r : rows)
    for (const char* c : {"ee_d_x", "ee_d_y", "ee_d_z"})
      desired.push_back(static_cast<float>(trace.column(c)[r]));
  return {{"target", vec(desiredPath.back())},
          {"desired", base::base64Floats(desired)},
          {"path", ends(taskPath)},
          {"cross", ends(taskCross)},
          {"color", rgb(kTaskMark)}};
}

nlohmann::json ArmFrames::replay(const sim::Trace& trace, int count) const {
  if (count < 1) throw std::invalid_argument("ArmFrames::replay: count must be at least 1");
  if (trace.rowCount() != impl_->t.size())
    throw std::invalid_argument("ArmFrames::replay: not the trace the frames were made from");
  const Impl& m = *impl_;
  const std::vector<std::size_t> rows = m.rowsAt(count);
  // The task's marks left out of the scenes: the replay holds them once, apart ("task").
  const std::vector<Scene> first = m.scenes(rows.front(), Impl::Decor::NoTaskMarks, &m.camera);
  std::vector<Poses> poses(first.size());
  json t = json::array();
  for (std::size_t r : rows) {
    t.push_back(m.t[r]);
    const std::vector<Scene> sc = m.scenes(r, Impl::Decor::NoTaskMarks, &m.camera);
    for (std::size_t v = 0; v < sc.size(); ++v) {
      if (sc[v].solids.size() != first[v].solids.size())
        throw std::logic_error("ArmFrames::replay: a pose draws another number of solids");
      std::vector<Eigen::Affine3d> one;
      for (const graphics::render::Solid& d : sc[v].solids) one.push_back(d.transform);
      poses[v].push_back(std::move(one));
    }
  }
  json views = json::array();
  MeshTable table;
  for (std::size_t v = 0; v < first.size(); ++v) {
    json view = viewJson(first[v], table);
    view["title"] = m.opt.titles ? m.titles()[v] : "";
    packPoses(poses[v], view["solids"], view);
    views.push_back(std::move(view));
  }
  std::vector<float> ee, com;
  for (std::size_t r : rows) {
    for (const char* c : {"ee_x", "ee_y", "ee_z"}) {
      const std::vector<float> one = columnAt(trace, c, {r});
      if (!one.empty()) ee.push_back(one.front());
    }
    for (const char* c : {"com_x", "com_y", "com_z"}) {
      const std::vector<float> one = columnAt(trace, c, {r});
      if (!one.empty()) com.push_back(one.front());
    }
  }
  const Scene& s = first.front();
  const double aspect = static_cast<double>(m.opt.width) / (m.opt.height - m.viewBand);
  json d = {{"t", t},
            {"rows", json(rows)},
            {"views", views},
            {"camera", cameraJson(m.camera, aspect)},
            {"frame",
             {{"width", m.opt.width},
              {"height", m.opt.height},
              {"gap", m.opt.gap_px},
              {"band", m.viewBand}}},
            {"background", rgb(s.background)},
            {"light",
             {{"to_light", vec(s.lighting.toLight)},
              {"ambient", s.lighting.ambient},
              {"diffuse", s.lighting.diffuse},
              {"specular", s.lighting.specular},
              {"shininess", s.lighting.shininess}}},
            {"grid", gridJson(s.grid)},
            {"joints", m.jointNames},
            {"q", base::base64Floats(rowsOf(m.q, rows))},
            {"torque", base::base64Floats(rowsOf(m.tau, rows))},
            {"torque_symbol", m.torqueSymbol},
            {"ee", base::base64Floats(ee)},
            {"com", base::base64Floats(com)}};
  if (m.task()) d["task"] = m.taskJson(trace, rows);
  if (!table.meshes.empty()) d["meshes"] = table.meshes;
  if (table.left_out) d["mesh_note"] = table.note();
  return d;
}

}  // namespace spacearm::report
