// The replay's and the read-out plots' embedded data: decoded, they give back the trace's rows
// and the poses that the frames draw (Table 4's forward kinematics by hand), a system picture's
// view included.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "graphics/raster/Png.h"
#include "model/ManipulatorParameters.h"
#include "report/RunPlotData.h"
#include "report/frames/ArmFrames.h"
#include "report/frames/SystemPicture.h"
#include "report/pages/Pages.h"

using namespace spacearm;

namespace {

// Base64 back to float32s (the test's own decoder).
std::vector<float> floats(const std::string& b64) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : 63;
  };
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i + 3 < b64.size(); i += 4) {
    const std::uint32_t n = (value(b64[i]) << 18) | (value(b64[i + 1]) << 12) |
                            ((b64[i + 2] == '=' ? 0 : value(b64[i + 2])) << 6) |
                            (b64[i + 3] == '=' ? 0 : value(b64[i + 3]));
    bytes.push_back(n >> 16);
    if (b64[i + 2] != '=') bytes.push_back((n >> 8) & 255);
    if (b64[i + 3] != '=') bytes.push_back(n & 255);
  }
  std::vector<float> out(bytes.size() / 4);
  std::memcpy(out.data(), bytes.data(), out.size() * 4);
  return out;
}

constexpr double kPi = 3.14159265358979323846;

// t, q2, q3, tau2, tau3 and the base attitude (a turn `yaw` about z) of each row.
sim::Trace poses(const std::vector<std::array<double, 4>>& rows) {
  sim::Trace tr({"t", "q2", "q3", "tau2", "tau3", "base_qw", "base_qx", "base_qy", "base_qz"});
  for (const auto& r : rows)
    tr.appendRow(
        {r[0], r[1], r[2], 10 * r[0], -r[0], std::cos(r[3] / 2), 0, 0, std::sin(r[3] / 2)});
  return tr;
}

// Whether a sphere of the replay's view is centred at (x, y) at an instant.
bool sphereAt(const nlohmann::json& view, int instant, const Eigen::Vector2d& at) {
  const std::vector<float> frames_at = floats(view["poses"]);
  const int leaders = view["leaders"];
  for (const nlohmann::json& s : view["solids"]) {
    if (s[0] != "sphere" || s[4] < 0) continue;
    const int k = s[4];
    const float* f = &frames_at[(instant * leaders + k) * 7];
    const Eigen::Affine3d leader =
        Eigen::Translation3d(f[0], f[1], f[2]) * Eigen::Quaterniond(f[6], f[3], f[4], f[5]);
    const Eigen::Vector3d centre = leader * Eigen::Vector3d(s[5][9], s[5][10], s[5][11]);
    if ((centre.head<2>() - at).norm() < 1e-6) return true;
  }
  return false;
}

}  // namespace

TEST(RunPlotData, KeepsEveryKthRowAndTheLastOfTheFiguresColumns) {
  sim::Trace tr({"t", "e2", "e3", "u2", "V", "q2"});
  for (int r = 0; r < 1000; ++r)
    tr.appendRow({0.01 * r, std::sin(0.01 * r), 0.5 * r, -1.0 * r, 2.0 * r, 7});
  const nlohmann::json d = report::runPlotData(tr, 100);
  // The least step keeping at most 100 rows of 1000 with the last: ceil(999 / 99) = 11.
  EXPECT_EQ(d["rows"], nlohmann::json({0, 11, 999}));
  const std::vector<float> t = floats(d["t"]);
  ASSERT_EQ(t.size(), 92u);  // rows 0, 11, ..., 990 and 999
  EXPECT_FLOAT_EQ(t[1], 0.11f);
  EXPECT_FLOAT_EQ(t.back(), 9.99f);
  ASSERT_EQ(d["plots"].size(), 3u);  // error, torque, Lyapunov: no S, no base_yaw
  EXPECT_EQ(d["plots"][0]["series"][1]["name"], "e3");
  const std::vector<float> e3 = floats(d["plots"][0]["series"][1]["values"]);
  EXPECT_FLOAT_EQ(e3[2], 11.0f);  // row 22
  EXPECT_EQ(d["plots"][1]["series"].size(), 1u);
  EXPECT_EQ(d["plots"][2]["title"], "Lyapunov function V");
}

TEST(ArmReplay, PosesPutTheJointsWhereTable4Does) {
  // Stretched along +x, then joint 2 at 90 degrees, then the base turned 90 degrees.
  const sim::Trace tr = poses({{0, 0, 0, 0}, {1, kPi / 2, 0, 0}, {2, 0, 0, kPi / 2}});
  report::ArmFrameOptions o;
  o.show_desired = false;
  const report::ArmFrames frames(model::table4(), tr, o);
  const nlohmann::json d = frames.replay(tr, 3);
  EXPECT_EQ(d["t"], nlohmann::json({0, 1, 2}));
  EXPECT_EQ(floats(d["q"]), (std::vector<float>{0, 0, static_cast<float>(kPi / 2), 0, 0, 0}));
  EXPECT_EQ(floats(d["torque"]), (std::vector<float>{0, 0, 10, -1, 20, -2}));
  ASSERT_EQ(d["views"].size(), 2u);  // side by side
  // Table 4 (base 4 kg, R1 = 0.5; links 1 kg, L = R = 0.5) by hand at row 1 (q2 = 90 deg): with
  // C1 = 0, J2 = (0.5, 0), C2 = (0.5, 0.5), J3 = (0.5, 1), C3 = (0.5, 1.5), so
  // C0 = (4 C1 + C2 + C3) / 6 = (1/6, 1/3) and joint 3 is at J3 - C0 = (1/3, 2/3).
  EXPECT_TRUE(sphereAt(d["views"][0], 1, {1.0 / 3, 2.0 / 3}))
      << "no sphere of view 0 at joint 3 (1/3, 2/3) at t = 1 s";
  EXPECT_THROW(frames.replay(tr, 0), std::invalid_argument);
}

// The poses of `poses` with a task's desired end-effector point: from (-0.5, 1.2, 0) at t = 0 along
// +x, 0.55 m a second, to the target (0.6, 1.2, 0) at t = 2 s.
sim::Trace withTask(const sim::Trace& plain) {
  std::vector<std::string> cols = plain.columns();
  for (const char* c : {"ee_d_x", "ee_d_y", "ee_d_z"}) cols.push_back(c);
  sim::Trace tr(cols);
  for (std::size_t r = 0; r < plain.rowCount(); ++r) {
    std::vector<double> row;
    for (const std::string& c : plain.columns()) row.push_back(plain.column(c)[r]);
    const double t = plain.column("t")[r];
    row.insert(row.end(), {-0.5 + 0.55 * t, 1.2, 0});
    tr.appendRow(row);
  }
  return tr;
}

// Distance from p to the polyline through the points.
double toPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& line) {
  double best = (p - line.front()).norm();
  for (std::size_t k = 1; k < line.size(); ++k) {
    const Eigen::Vector3d a = line[k - 1], ab = line[k] - a;
    const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (a + s * ab)).norm());
  }
  return best;
}

TEST(ArmReplay, ATaskRunCarriesItsTargetAndDesiredPathAsTheTraceHasThem) {
  const sim::Trace plain = poses({{0, 0, 0, 0}, {1, kPi / 2, 0, 0}, {2, 0, 0, kPi / 2}});
  const sim::Trace tr = withTask(plain);
  const report::ArmFrames frames(model::table4(), tr);
  const nlohmann::json d = frames.replay(tr, 3);
  ASSERT_TRUE(d.contains("task"));
  const nlohmann::json& task = d["task"];
  // The target: the desired point of the last row, as trace.csv has it.
  EXPECT_EQ(task["target"], nlohmann::json({tr.column("ee_d_x").back(), tr.column("ee_d_y").back(),
                                            tr.column("ee_d_z").back()}));
  EXPECT_NEAR(task["target"][0].get<double>(), 0.6, 1e-12);
  const std::vector<float> desired = floats(task["desired"]);
  ASSERT_EQ(desired.size(), 9u);
  for (int i = 0; i < 3; ++i) {
    const std::size_t row = d["rows"][i];
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(desired[3 * i + k],
                static_cast<float>(tr.column(std::string("ee_d_") + "xyz"[k])[row]));
  }
  // The dashes lie on the desired path, 1.1 m of it: at least 5 of them, none longer than the
  // path; the X's two strokes cross at the target.
  const std::vector<Eigen::Vector3d> line = {{-0.5, 1.2, 0}, {0.05, 1.2, 0}, {0.6, 1.2, 0}};
  const std::vector<float> path = floats(task["path"]), cross = floats(task["cross"]);
  ASSERT_EQ(path.size() % 6, 0u);
  EXPECT_GE(path.size() / 6, 5u);
  double drawn = 0;
  for (std::size_t i = 0; i + 5 < path.size(); i += 6) {
    const Eigen::Vector3d a(path[i], path[i + 1], path[i + 2]),
        b(path[i + 3], path[i + 4], path[i + 5]);
    EXPECT_LT(toPolyline(a, line), 1e-6);
    EXPECT_LT(toPolyline(b, line), 1e-6);
    drawn += (b - a).norm();
  }
  EXPECT_GT(drawn, 0.4 * 1.1);  // dashes 9 px on, 6 px off: 60 % of the path
  EXPECT_LT(drawn, 0.8 * 1.1);
  ASSERT_EQ(cross.size(), 12u);
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((cross[6 * s + k] + cross[6 * s + 3 + k]) / 2, task["target"][k].get<double>(),
                  1e-6);
  // The C0 marker's lines are the view's own, the task's apart.
  const std::vector<float> c0 =
      floats(report::ArmFrames(model::table4(), plain).replay(plain, 3)["views"][0]["lines"]);
  EXPECT_EQ(floats(d["views"][0]["lines"]), c0);
  // A run without a task has none.
  EXPECT_FALSE(report::ArmFrames(model::table4(), plain).replay(plain, 3).contains("task"));
}

// A system picture's view: the same scene as a one-instant replay (the free-floating system
// alone, as the picture draws it), at the picture's view size, the picture itself unchanged.
TEST(ArmReplay, ASystemPicturesViewIsItsPoseAtOneInstant) {
  Eigen::VectorXd q(2);
  q << kPi / 2, 0;
  report::SystemPictureOptions o;
  o.width = 400;
  o.height = 250;
  const report::SystemPicture still =
      report::drawSystemPicture(model::table4(), q, Eigen::Quaterniond::Identity(), o);
  EXPECT_TRUE(still.view.is_null());
  o.with_view = true;
  const report::SystemPicture pic =
      report::drawSystemPicture(model::table4(), q, Eigen::Quaterniond::Identity(), o);
  EXPECT_EQ(graphics::raster::encodePng(pic.image), graphics::raster::encodePng(still.image));
  const nlohmann::json& d = pic.view;
  EXPECT_EQ(d["t"], nlohmann::json({0}));
  EXPECT_EQ(d["rows"], nlohmann::json({0}));
  EXPECT_EQ(floats(d["q"]), (std::vector<float>{static_cast<float>(kPi / 2), 0}));
  ASSERT_EQ(d["views"].size(), 1u);  // no DEM beside it
  EXPECT_EQ(d["frame"]["width"], pic.view_width);
  EXPECT_EQ(d["frame"]["height"], pic.view_height);
  EXPECT_DOUBLE_EQ(d["camera"]["aspect"].get<double>(), 400.0 / 250.0);
  // Joint 3 where Table 4 puts it at q2 = 90 degrees (the test above): (1/3, 2/3) from C0.
  EXPECT_TRUE(sphereAt(d["views"][0], 0, {1.0 / 3, 2.0 / 3}));
  EXPECT_FALSE(sphereAt(d["views"][0], 0, {2.0 / 3, 1.0 / 3}));
  // The view's labels are the picture's, each at its body's centre of mass: link 3's (body 2) at
  // C3 - C0 = (0.5, 1.5) - (1/6, 1/3) = (1/3, 7/6) by the same hand kinematics.
  ASSERT_EQ(d["labels"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(d["labels"][i][0], pic.labels[i].text);
  EXPECT_EQ(d["labels"][2][0], "link 3");
  const nlohmann::json& at = d["labels"][2][1];
  EXPECT_NEAR(at[0].get<double>(), 1.0 / 3, 1e-9);
  EXPECT_NEAR(at[1].get<double>(), 7.0 / 6, 1e-9);
  EXPECT_NEAR(at[2].get<double>(), 0, 1e-9);
}

// An OBJ file of `n` x `n` squares in the z = 0 plane from (0, 0) to (1, 1), two triangles each.
std::string squaresObj(const std::filesystem::path& path, int n) {
  std::ofstream f(path);
  for (int r = 0; r <= n; ++r)
    for (int c = 0; c <= n; ++c) f << "v " << double(c) / n << " " << double(r) / n << " 0\n";
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const int a = r * (n + 1) + c + 1, b = a + 1, d = a + n + 1, e = d + 1;
      f << "f " << a << " " << b << " " << e << "\nf " << a << " " << e << " " << d << "\n";
    }
  return path.string();
}

TEST(ArmReplay, HoldsEachMeshOnceAndLeavesOutThoseOverTheCap) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("spacearm-replay-mesh-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  model::ManipulatorParameters p = model::table4();
  model::Visual small;
  small.shape = model::Visual::Shape::Mesh;
  small.mesh_file = squaresObj(dir / "small.obj", 1);  // 2 triangles
  small.size = Eigen::Vector3d(2, 2, 2);
  p.bodies[1].visuals = {small};
  p.bodies[2].visuals = {small};  // the same file on another link: held once
  model::Visual big = small;
  // 71 x 71 squares: 10 082 triangles, over the cap once the 2 are in.
  big.mesh_file = squaresObj(dir / "big.obj", 71);
  p.bodies[0].visuals = {big};
  const sim::Trace tr = poses({{0, 0, 0, 0}, {1, kPi / 2, 0, 0}});
  report::ArmFrameOptions o;
  o.show_desired = false;
  const nlohmann::json d = report::ArmFrames(p, tr, o).replay(tr, 2);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(d["meshes"].size(), 1u);
  const std::vector<float> at = floats(d["meshes"][0]["positions"]);
  ASSERT_EQ(at.size(), 2u * 3 * 3);  // 2 flat triangles, their corners each
  EXPECT_FALSE(d["meshes"][0].contains("indices"));
  for (float v : at) EXPECT_TRUE(v == 0 || v == 1) << v;
  const std::vector<float> normals = floats(d["meshes"][0]["normals"]);
  for (std::size_t k = 0; k < normals.size(); k += 3) EXPECT_EQ(std::abs(normals[k + 2]), 1.0f);
  // The big mesh is named in the note and drawn by no solid; the small one by both links.
  EXPECT_EQ(d["mesh_note"],
            "The replay leaves out 1 mesh of 10082 triangles (it holds at most 10000 in all, to "
            "keep the page small); the frames draw them.");
  int drawn = 0, left_out = 0;
  for (const nlohmann::json& s : d["views"][0]["solids"]) {
    if (s[0] != "mesh") continue;
    (s[6]["mesh"] == 0 ? drawn : left_out) += 1;
    EXPECT_TRUE(s[6]["two_sided"].get<bool>());
    if (s[6]["mesh"] != 0) continue;
    // The mesh's scale 2 in the solid's own transform from its leader.
    EXPECT_NEAR(Eigen::Vector3d(s[5][0], s[5][1], s[5][2]).norm(), 2, 1e-6);
  }
  EXPECT_EQ(drawn, 2);
  EXPECT_EQ(left_out, 1);
}

TEST(ScriptText, NothingInItCanEndTheScriptElement) {
  const std::string s = report::scriptText({{"title", "</script><!-- a"}, {"v", NAN}});
  EXPECT_EQ(s, "{\"title\":\"\\u003c/script>\\u003c!-- a\",\"v\":null}");
}
