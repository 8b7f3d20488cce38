// A task run's marks in the arm frames: the target crossed where the frames' camera, projected by
// hand, puts it, and the desired path dashed along its line; a run without a task has neither.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "graphics/raster/Image.h"
#include "model/ManipulatorParameters.h"
#include "report/frames/ArmFrames.h"
#include "report/frames/CaseFrames.h"

using namespace spacearm;
using graphics::raster::Image;
using graphics::raster::Rgba8;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Table 4 stretched along +x, then joint 2 at 90 deg, then the base turned 90 deg; with a task,
// the desired point goes from (-0.5, 1.2, 0) along +x at 0.55 m/s to the target (0.6, 1.2, 0).
// With `desired`, a desired pose (qd) equal to the pose.
sim::Trace trace(bool task, bool desired = false) {
  std::vector<std::string> cols = {"t", "q2", "q3", "base_qw", "base_qx", "base_qy", "base_qz"};
  if (task) cols.insert(cols.end(), {"ee_d_x", "ee_d_y", "ee_d_z"});
  if (desired) cols.insert(cols.end(), {"qd2", "qd3"});
  sim::Trace tr(cols);
  const double rows[3][3] = {{0, 0, 0}, {1, kPi / 2, 0}, {2, 0, kPi / 2}};  // t, q2, yaw
  for (const auto& r : rows) {
    std::vector<double> v = {r[0], r[1], 0, std::cos(r[2] / 2), 0, 0, std::sin(r[2] / 2)};
    if (task) v.insert(v.end(), {-0.5 + 0.55 * r[0], 1.2, 0});
    if (desired) v.insert(v.end(), {r[1], 0});
    tr.appendRow(v);
  }
  return tr;
}

// The pixel of a world point in view `view` of a frame without titles or caption, from the
// camera's own numbers (orthographic: the top view of a planar run): right = forward x up.
Eigen::Vector2d byHand(const report::ArmFrames& f, const Eigen::Vector3d& p, int view) {
  const graphics::render::Camera& c = f.camera();
  const report::ArmFrameOptions& o = f.options();
  EXPECT_EQ(c.projection, graphics::render::Projection::Orthographic);
  const Eigen::Vector3d fwd = (c.target - c.eye).normalized();
  const Eigen::Vector3d right = fwd.cross(c.up).normalized(), up = right.cross(fwd);
  const double h = c.halfHeight, w = h * o.width / o.height;
  const Eigen::Vector3d d = p - c.target;
  return {view * (o.width + o.gap_px) + o.width / 2.0 * (1 + d.dot(right) / w),
          o.height / 2.0 * (1 - d.dot(up) / h)};
}

bool dark(Rgba8 c) {
  return std::max({c.r, c.g, c.b}) < 90;
}

// The darkest pixel within 1 px of p (the marks are 2 px wide, antialiased).
Rgba8 darkest(const Image& im, const Eigen::Vector2d& p) {
  Rgba8 best{255, 255, 255, 255};
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Rgba8 c =
          im.at(static_cast<int>(std::floor(p.x())) + dx, static_cast<int>(std::floor(p.y())) + dy);
      if (c.r + c.g + c.b < best.r + best.g + best.b) best = c;
    }
  return best;
}

report::ArmFrameOptions bare() {
  report::ArmFrameOptions o;
  o.titles = false;
  o.caption = false;
  o.show_desired = false;
  return o;
}

}  // namespace

TEST(ArmFramesTask, TheTargetIsCrossedWhereTheCameraProjectsIt) {
  const report::ArmFrames with(model::table4(), trace(true), bare());
  const report::ArmFrames without(model::table4(), trace(false), bare());
  const Image a = with.frame(0), b = without.frame(0);
  ASSERT_EQ(a.height(), bare().height);
  const Eigen::Vector3d target(0.6, 1.2, 0);
  for (int view : {0, 1}) {
    const Eigen::Vector2d p = byHand(with, target, view);
    EXPECT_NEAR((p - with.toFramePixel(target, view)).norm(), 0, 0.5);
    // In the view, clear of its edges: the framing keeps the marks in it.
    EXPECT_GT(p.x(), view * (bare().width + bare().gap_px) + 10);
    EXPECT_GT(p.y(), 10);
    EXPECT_TRUE(dark(darkest(a, p))) << "view " << view << " at " << p.transpose();
    // The X's arms: 1.6 C0 marker radii along the diagonals; 6 px out, still on them.
    for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1)}) {
      EXPECT_TRUE(dark(darkest(a, p + 6 * dir.normalized()))) << "view " << view;
      EXPECT_TRUE(dark(darkest(a, p - 6 * dir.normalized()))) << "view " << view;
    }
    // The desired path's first dash starts at its first point, 9 px long: 4 px along it.
    const Eigen::Vector2d start = byHand(with, Eigen::Vector3d(-0.5, 1.2, 0), view);
    const Eigen::Vector2d along = (p - start).normalized();
    EXPECT_TRUE(dark(darkest(a, start + 4 * along))) << "view " << view;
  }
  // Without a task, nothing dark there (the camera differs: the marks widened the framing).
  for (int view : {0, 1}) {
    const Rgba8 c = darkest(b, byHand(without, target, view));
    EXPECT_FALSE(dark(c)) << "view " << view;
  }
}

TEST(ArmFramesTask, TheDesiredPathIsDashed) {
  const report::ArmFrames f(model::table4(), trace(true), bare());
  const Image im = f.frame(0);
  const Eigen::Vector2d a = byHand(f, Eigen::Vector3d(-0.5, 1.2, 0), 0);
  const Eigen::Vector2d b = byHand(f, Eigen::Vector3d(0.6, 1.2, 0), 0);
  // Along the path from its start to 12 px short of the target's X: dark and light runs, on
  // about 9 of every 15 px.
  const double len = (b - a).norm() - 12;
  int on = 0, changes = 0;
  bool last = true;
  for (int s = 0; s < static_cast<int>(len); ++s) {
    const Eigen::Vector2d p = a + s * (b - a).normalized();
    const bool d =
        dark(im.at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))));
    on += d;
    changes += d != last;
    last = d;
  }
  EXPECT_GE(changes, 2 * static_cast<int>(len / 15) - 2) << len;
  EXPECT_NEAR(static_cast<double>(on) / len, 0.6, 0.15);
}

// At the animation's size, the phase along this path comes within a rounding of a dash's end:
// the dashes still end there (the step once shrank to nothing, adding dashes until memory ran out).
TEST(ArmFramesTask, DashesEndOnARoundingOfADashsEnd) {
  const report::ArmFrames f(model::table4(), trace(true, true),
                            report::caseAnimationOptions(scenario::Scenario()));
  EXPECT_EQ(f.frame(0).width(), f.options().width);
}

// The legend, the task's item included ("dashed: desired path, × target"), whole at each size
// the report draws frames: the still frame's two views, the animation's one (too narrow for the
// legend on one line), and each without a caption. Text cut at the frame's edge would leave ink
// in its right padding; the legend's lines keep it blank.
TEST(ArmFramesTask, TheLegendFitsTheFrame) {
  const scenario::Scenario sc;
  for (report::ArmFrameOptions o : {report::caseFrameOptions(sc), report::caseAnimationOptions(sc)})
    for (bool caption : {true, false}) {
      o.caption = caption;
      const report::ArmFrames f(model::table4(), trace(true, true), o);
      const Image im = f.frame(0);
      const int width = o.side_by_side ? 2 * o.width + o.gap_px : o.width;
      ASSERT_EQ(im.width(), width);
      ASSERT_GT(im.height(), o.height);
      int ink = 0, margin = 0;  // under the views: anywhere, and in the 8 px at the right edge
      for (int y = o.height; y < im.height(); ++y)
        for (int x = 0; x < width; ++x) {
          const Rgba8 c = im.at(x, y);
          const bool inked = std::min({c.r, c.g, c.b}) < 200;
          ink += inked;
          margin += inked && x >= width - 8;
        }
      EXPECT_GT(ink, 500) << width << " px, caption " << caption;
      EXPECT_EQ(margin, 0) << width << " px, caption " << caption;
    }
}
