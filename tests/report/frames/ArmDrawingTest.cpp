// What the arm frames draw for each body: the equivalent base box and its mount, URDF visuals at
// their origins, meshes read from files, and the stick figure when a mesh cannot be read.
#include "report/frames/ArmDrawing.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "plant/NoTorque.h"
#include "report/frames/BaseBox.h"

using namespace spacearm;
using graphics::render::Shape;
using graphics::render::Solid;

namespace {

struct Posed {
  graphics::render::Scene scene;
  Eigen::Affine3d base;  // the base's body frame in the world
};

Posed pose(const model::ManipulatorParameters& p, const report::ArmDrawing& drawing) {
  plant::Plant plant(plant::PlantKind::FreeFloating, p, std::make_shared<plant::NoTorque>());
  SimTK::State s = plant.system().getDefaultState();
  const Eigen::Quaterniond attitude(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
  plant.setPose(s, Eigen::VectorXd::Constant(p.armLinkCount(), 0.3), attitude);
  Posed out{drawing.posed(plant, s), Eigen::Affine3d::Identity()};
  const SimTK::Transform& X =
      plant.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(1)).getBodyTransform(s);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.base.linear()(r, c) = X.R()[r][c];
    out.base.translation()[r] = X.p()[r];
  }
  return out;
}

TEST(ArmDrawing, TheBaseIsItsEquivalentBoxWithAMountToTheFirstJoint) {
  const model::ManipulatorParameters p = model::table4();
  const report::ArmDrawing drawing(plant::PlantKind::FreeFloating, p);
  const Posed posed = pose(p, drawing);
  // The first solid is the base box: centred at the base's centre of mass, edges sqrt(0.6) m.
  const Solid& box = posed.scene.solids.front();
  ASSERT_EQ(box.shape, Shape::Box);
  EXPECT_TRUE(box.transform.translation().isApprox(posed.base.translation(), 1e-12));
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(box.transform.linear().col(k).norm(), std::sqrt(0.6) / 2, 1e-12);
  // The mount: a rod (cylinder) from the box's face, 0.387 m out along x, to J2 at 0.5 m.
  const Solid& mount = posed.scene.solids[1];
  ASSERT_EQ(mount.shape, Shape::Cylinder);
  const double length = 2 * mount.transform.linear().col(1).norm();
  EXPECT_NEAR(length, 0.5 - std::sqrt(0.6) / 2, 1e-12);
  EXPECT_NEAR(mount.transform.linear().col(0).norm(), 1.2 * 0.05, 1e-12);
  const Eigen::Vector3d middle = posed.base.inverse() * mount.transform.translation();
  EXPECT_NEAR(middle.x(), (0.5 + std::sqrt(0.6) / 2) / 2, 1e-12);
}

TEST(ArmDrawing, AVisualIsDrawnAtItsOriginInItsBody) {
  model::ManipulatorParameters p = model::table4();
  model::Visual v;
  v.shape = model::Visual::Shape::Box;
  v.size = Eigen::Vector3d(0.2, 0.4, 0.6);
  v.pose.translate(Eigen::Vector3d(0.1, -0.2, 0.3));
  p.bodies[0].visuals.push_back(v);
  const report::ArmDrawing drawing(plant::PlantKind::FreeFloating, p);
  EXPECT_TRUE(drawing.warnings().empty());
  const Posed posed = pose(p, drawing);
  const Solid& box = posed.scene.solids.front();
  ASSERT_EQ(box.shape, Shape::Box);
  EXPECT_TRUE(
      box.transform.translation().isApprox(posed.base * Eigen::Vector3d(0.1, -0.2, 0.3), 1e-12));
  EXPECT_NEAR(box.transform.linear().col(2).norm(), 0.3, 1e-12);
  // The visual replaces the equivalent box: no other solid on the base's centre.
  for (std::size_t i = 1; i < posed.scene.solids.size(); ++i)
    EXPECT_FALSE(
        posed.scene.solids[i].transform.translation().isApprox(posed.base.translation(), 1e-9))
        << "solid " << i;
}

TEST(ArmDrawing, AMeshFileIsReadAndAMissingOneLeavesTheStickFigure) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "spacearm-mesh-test";
  std::filesystem::create_directories(dir);
  const std::string stl = (dir / "tetra.stl").string();
  {
    std::ofstream f(stl);
    f << "solid t\n";
    const double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const auto& t : faces) {
      f << "facet normal 0 0 0\nouter loop\n";
      for (int k : t) f << "vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
      f << "endloop\nendfacet\n";
    }
    f << "endsolid t\n";
  }
  model::ManipulatorParameters p = model::table4();
  model::Visual mesh;
  mesh.shape = model::Visual::Shape::Mesh;
  mesh.mesh_file = stl;
  mesh.size = Eigen::Vector3d::Constant(0.5);
  p.bodies[1].visuals.push_back(mesh);
  const report::ArmDrawing read(plant::PlantKind::FreeFloating, p);
  EXPECT_TRUE(read.warnings().empty());
  const Posed posed = pose(p, read);
  int meshes = 0;
  for (const Solid& s : posed.scene.solids)
    if (s.shape == Shape::Mesh) {
      ++meshes;
      ASSERT_TRUE(s.mesh);
      EXPECT_EQ(s.mesh->indices.size(), 12u);  // 4 triangles
    }
  EXPECT_EQ(meshes, 1);

  p.bodies[1].visuals[0].mesh_file = (dir / "missing.dae").string();
  const report::ArmDrawing missing(plant::PlantKind::FreeFloating, p);
  ASSERT_EQ(missing.warnings().size(), 1u);
  EXPECT_NE(missing.warnings()[0].find("missing.dae"), std::string::npos) << missing.warnings()[0];
  const report::ArmDrawing stick(plant::PlantKind::FreeFloating, model::table4());
  EXPECT_EQ(pose(p, missing).scene.solids.size(), pose(model::table4(), stick).scene.solids.size());
  std::filesystem::remove_all(dir);
}

}  // namespace
