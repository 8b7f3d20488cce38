// The run's one camera frames every body over the run, with its drawn size, for arms of 0.1 m,
// 2 m and 17 m in every view; nothing touches a view's edge; a frame against a reference image.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <memory>

#include "graphics/raster/Png.h"
#include "graphics/render/TestSupport.h"
#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"
#include "plant/NoTorque.h"
#include "plant/Plant.h"
#include "report/frames/ArmDrawing.h"
#include "report/frames/ArmFrames.h"
#include "report/frames/BaseBox.h"

using namespace spacearm;
using graphics::raster::Image;

namespace {

// A 3-joint spatial arm (axes z, y, y) of total length `length` (the base's centre of mass to
// the end effector, ArmSizes::armLength) on a base of side 0.3 length, as 5 % of the length of
// the mount, then 3 links of equal lengths.
model::ManipulatorParameters spatialArm(double length) {
  model::ManipulatorParameters p;
  const double mount = 0.05 * length, link = (length - mount) / 3;
  model::BodyParameters base;
  base.mass = 500 * std::pow(length / 2, 3);
  base.inertia = model::isotropicInertia(base.mass * std::pow(0.3 * length, 2) / 6);
  base.R = Eigen::Vector3d(0, 0, mount);
  p.bodies.push_back(base);
  const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitY()};
  for (int k = 0; k < 3; ++k) {
    model::BodyParameters b;
    b.mass = 20 * std::pow(length / 2, 3);
    b.inertia = model::isotropicInertia(b.mass * link * link / 12);
    b.L = Eigen::Vector3d(0, 0, link / 2);
    b.R = Eigen::Vector3d(0, 0, link / 2);
    p.bodies.push_back(b);
    p.joint_axes.push_back(axes[k]);
  }
  return p;
}

// 31 rows over 3 s: the joints sweep and the base tilts about x.
struct SweptRun {
  sim::Trace trace{{"t", "q2", "q3", "q4", "base_qw", "base_qx", "base_qy", "base_qz"}};
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Quaterniond> attitude;
};

SweptRun sweep() {
  SweptRun run;
  for (int r = 0; r <= 30; ++r) {
    const double t = 0.1 * r;
    Eigen::VectorXd q(3);
    q << 1.4 * std::sin(t), 1.2 * t / 3, -2.0 * t / 3;
    const Eigen::Quaterniond a(Eigen::AngleAxisd(0.3 * t / 3, Eigen::Vector3d::UnitX()));
    run.trace.appendRow({t, q(0), q(1), q(2), a.w(), a.x(), a.y(), a.z()});
    run.q.push_back(q);
    run.attitude.push_back(a);
  }
  return run;
}

// Points of every body at every row (world), each with the radius drawn about it.
struct Mark {
  Eigen::Vector3d p;
  double r;
};

std::vector<Mark> sweptMarks(plant::PlantKind kind, const model::ManipulatorParameters& params,
                             const SweptRun& run) {
  plant::Plant plant(kind, params, std::make_shared<plant::NoTorque>());
  SimTK::State s = plant.system().getDefaultState();
  const report::ArmSizes z = report::armSizes(params);
  const bool dem = kind == plant::PlantKind::Dem;
  const model::DemParameters d = model::mapToDem(params);
  const report::EquivalentBox box =
      report::equivalentBox(params.bodies[0].mass, params.bodies[0].inertia);
  std::vector<Mark> marks;
  for (std::size_t row = 0; row < run.q.size(); ++row) {
    plant.setPose(s, run.q[row], run.attitude[row]);
    for (std::size_t i = 0; i < params.bodies.size(); ++i) {
      const SimTK::Transform& X = plant.matter()
                                      .getMobilizedBody(SimTK::MobilizedBodyIndex(int(i) + 1))
                                      .getBodyTransform(s);
      auto world = [&](const Eigen::Vector3d& b) {
        const SimTK::Vec3 w = X * SimTK::Vec3(b.x(), b.y(), b.z());
        return Eigen::Vector3d(w[0], w[1], w[2]);
      };
      const Eigen::Vector3d in =
          dem ? Eigen::Vector3d(-d.links[i].lc)
              : (i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(-params.bodies[i].L));
      const Eigen::Vector3d out =
          dem ? Eigen::Vector3d(d.links[i].W - d.links[i].lc) : params.bodies[i].R;
      marks.push_back({world(in), z.joint});
      marks.push_back({world(out), z.joint});
      marks.push_back({world(Eigen::Vector3d::Zero()), z.com});
      if (i == 0 && !dem)
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d corner((c & 1 ? 1 : -1) * box.half[0],
                                       (c & 2 ? 1 : -1) * box.half[1],
                                       (c & 4 ? 1 : -1) * box.half[2]);
          marks.push_back({world(box.axes * corner), 0.0});
        }
    }
  }
  return marks;
}

// Every mark, grown by its radius along each world axis, projects inside view `view` of the frame
// with `margin` px to spare, and below the title band (the title's 15 px line at the top).
void expectFramed(const report::ArmFrames& frames, const std::vector<Mark>& marks, int view,
                  const std::string& what) {
  const report::ArmFrameOptions& o = frames.options();
  const double x0 = view * (o.width + o.gap_px), margin = 2;
  int outside = 0;
  for (const Mark& m : marks)
    for (int k = 0; k < 7; ++k) {
      Eigen::Vector3d p = m.p;
      if (k > 0) p[(k - 1) / 2] += (k % 2 ? 1 : -1) * m.r;
      const Eigen::Vector2d px = frames.toFramePixel(p, view);
      const bool in = px.x() >= x0 + margin && px.x() <= x0 + o.width - margin && px.y() >= 20 &&
                      px.y() <= o.height - margin;
      if (!in && outside++ < 3)
        ADD_FAILURE() << what << ": " << p.transpose() << " at pixel " << px.transpose();
    }
  EXPECT_EQ(outside, 0) << what;
}

// No solid's pixel on the outer 2 px of view 0 (the grid, the background and edges only).
void expectNothingOnTheEdge(const Image& frame, const report::ArmFrameOptions& o,
                            const std::string& what) {
  int solid = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      if (x >= 2 && x < o.width - 2 && y >= 2 && y < o.height - 2) continue;
      const auto c = frame.at(x, y);
      const int lo = std::min({c.r, c.g, c.b}), hi = std::max({c.r, c.g, c.b});
      if ((lo < 140 || hi - lo > 40) && solid++ < 3)
        ADD_FAILURE() << what << ": pixel (" << x << ", " << y << ") is " << int(c.r) << " "
                      << int(c.g) << " " << int(c.b);
    }
  EXPECT_EQ(solid, 0) << what << ": solid pixels on the view's edge";
}

TEST(ArmFraming, EveryBodyOverTheRunIsInsideEveryView) {
  const SweptRun run = sweep();
  for (double length : {0.1, 2.0, 17.0}) {
    const model::ManipulatorParameters params = spatialArm(length);
    const std::vector<Mark> ff = sweptMarks(plant::PlantKind::FreeFloating, params, run);
    const std::vector<Mark> dem = sweptMarks(plant::PlantKind::Dem, params, run);
    for (const char* view : {"top", "front", "side", "iso", "auto"}) {
      report::ArmFrameOptions o;
      o.width = 320;
      o.height = 200;
      o.caption = false;
      o.view.name = view;
      const report::ArmFrames frames(params, run.trace, o);
      const std::string what = std::to_string(length) + " m arm, " + view + " view";
      expectFramed(frames, ff, 0, what + ", free-floating");
      expectFramed(frames, dem, 1, what + ", DEM");
      for (std::size_t row : {std::size_t{0}, std::size_t{15}, std::size_t{30}})
        expectNothingOnTheEdge(frames.frame(row), o, what + ", row " + std::to_string(row));
    }
  }
}

// Table 4 in the front view at one pose, against tests/report/frames/reference/ (written, and the
// test skipped, when missing: look at it before committing it).
TEST(ArmFraming, FrameMatchesTheReferenceImage) {
  const SweptRun run = sweep();
  report::ArmFrameOptions o;
  o.width = 320;
  o.height = 200;
  o.view.name = "iso";
  const report::ArmFrames frames(spatialArm(2.0), run.trace, o);
  const Image actual = frames.frame(20);
  const std::string ref =
      std::string(SPACEARM_SOURCE_DIR) + "/tests/report/frames/reference/spatial_arm_iso.png";
  if (!std::filesystem::exists(ref)) {
    std::filesystem::create_directories(std::filesystem::path(ref).parent_path());
    graphics::render::test::writePng(ref, actual);
    GTEST_SKIP() << "wrote the reference " << ref << "; look at it before committing";
  }
  const auto cmp =
      graphics::render::test::compareImages(graphics::render::test::readPng(ref), actual);
  if (!cmp.passed) {
    const std::string dir = graphics::render::test::outputDir();
    graphics::render::test::writePng(dir + "/spatial_arm_iso.actual.png", actual);
    graphics::render::test::writePng(dir + "/spatial_arm_iso.diff.png", cmp.diff);
  }
  EXPECT_TRUE(cmp.passed) << cmp.summary();
}

}  // namespace
