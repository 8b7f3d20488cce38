// readMeshFile: a Collada box written here read with its node transform and unit (its up axis
// left as written), an ASCII STL as before, and hostile files refused with their names.
#include "graphics/render/MeshFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "graphics/render/RenderError.h"

using namespace spacearm::graphics::render;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "spacearm-meshfile-test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A box of corners (+-1, +-2, +-3) in file units, 12 triangles, in a node moved by (10, 0, 0),
// with 1 unit = 0.1 m and Z up.
const char* kBoxDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="decimetre" meter="0.1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box">
      <mesh>
        <source id="box-pos">
          <float_array id="box-pos-array" count="24">
            -1 -2 -3  1 -2 -3  1 2 -3  -1 2 -3  -1 -2 3  1 -2 3  1 2 3  -1 2 3
          </float_array>
          <technique_common>
            <accessor source="#box-pos-array" count="8" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
        <triangles count="12">
          <input semantic="VERTEX" source="#box-vtx" offset="0"/>
          <p>0 2 1 0 3 2  4 5 6 4 6 7  0 1 5 0 5 4  1 2 6 1 6 5  2 3 7 2 7 6  3 0 4 3 4 7</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="boxnode">
        <translate>10 0 0</translate>
        <instance_geometry url="#box"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

Eigen::AlignedBox3f boundsOf(const TriangleMesh& m) {
  Eigen::AlignedBox3f b;
  for (const Eigen::Vector3f& p : m.positions) b.extend(p);
  return b;
}

TEST(MeshFile, ReadsAColladaBoxWithItsTransformAndUnit) {
  const auto path = scratch("box.dae");
  write(path, kBoxDae);
  const TriangleMesh m = readMeshFile(path.string());
  EXPECT_EQ(m.indices.size(), 36u);  // 12 triangles, each with its own three corners
  // By hand: x = 0.1 (10 +- 1) = 0.9 .. 1.1, y = 0.1 (+-2), z = 0.1 (+-3); Z_UP not turned to Y.
  const Eigen::AlignedBox3f b = boundsOf(m);
  EXPECT_NEAR(b.min().x(), 0.9f, 1e-6f);
  EXPECT_NEAR(b.max().x(), 1.1f, 1e-6f);
  EXPECT_NEAR(b.min().y(), -0.2f, 1e-6f);
  EXPECT_NEAR(b.max().y(), 0.2f, 1e-6f);
  EXPECT_NEAR(b.min().z(), -0.3f, 1e-6f);
  EXPECT_NEAR(b.max().z(), 0.3f, 1e-6f);
  // Flat normals of unit length, each along one axis of the box.
  for (const Eigen::Vector3f& n : m.normals) {
    EXPECT_NEAR(n.norm(), 1.0f, 1e-6f);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0f, 1e-6f);
  }
}

TEST(MeshFile, ReadsAnAsciiStlAsBefore) {
  const auto path = scratch("tri.stl");
  write(path,
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 3 0\n"
        "endloop\nendfacet\nendsolid t\n");
  const TriangleMesh m = readMeshFile(path.string());
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[1], Eigen::Vector3f(2, 0, 0));
  EXPECT_EQ(m.positions[2], Eigen::Vector3f(0, 3, 0));
  EXPECT_EQ(m.normals[0], Eigen::Vector3f(0, 0, 1));
}

void expectRefusal(const std::filesystem::path& path, const std::string& why) {
  try {
    readMeshFile(path.string());
    ADD_FAILURE() << path << " was read";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.filename().string()), std::string::npos) << what;
    EXPECT_NE(what.find(why), std::string::npos) << what;
  }
}

TEST(MeshFile, RefusesHostileColladaFiles) {
  const auto garbage = scratch("garbage.dae");
  write(garbage, "<COLLADA><library_geometries><geometry><mesh><source>");
  expectRefusal(garbage, "cannot be read as a Collada mesh");
  const auto empty = scratch("empty.dae");
  write(empty, "");
  expectRefusal(empty, "empty.dae");
  // Over the cap: refused from its size, before a byte is read (a sparse file).
  const auto huge = scratch("huge.dae");
  write(huge, "");
  std::filesystem::resize_file(huge, kMeshFileCap + 1);
  expectRefusal(huge, "huge.dae");
  std::filesystem::remove(huge);
  const auto huge_stl = scratch("huge.stl");
  write(huge_stl, "");
  std::filesystem::resize_file(huge_stl, kMeshFileCap + 1);
  expectRefusal(huge_stl, "huge.stl");
  std::filesystem::remove(huge_stl);
  expectRefusal(scratch("model.3ds"), "are not read");
}

}  // namespace
