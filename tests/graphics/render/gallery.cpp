// Not a test: writes example frames (arm with ghost and caption, filmstrip, side by side,
// overlay, animated WebP) to a directory for a person to look at, and times 800x600 frames.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "TestArm.h"
#include "TestSupport.h"
#include "graphics/render/Animation.h"
#include "graphics/render/Caption.h"
#include "graphics/render/Compose.h"
#include "graphics/render/Filmstrip.h"
#include "graphics/render/Renderer.h"
#include "graphics/render/SimbodyScene.h"

using namespace spacearm::graphics::render;
namespace graphics = spacearm::graphics;
using spacearm::graphics::render::test::writeFile;
using spacearm::graphics::render::test::writePng;

namespace {

struct Pose {
  double t, x, y, theta, q1, q2;
};

Pose poseAt(double t) {
  const double q1 = 0.9 * std::sin(0.6 * t), q2 = 1.1 * std::sin(0.9 * t + 0.4);
  return Pose{t, -0.05 * q1, -0.04 * q2, -0.12 * q1 - 0.05 * q2, q1, q2};
}

Scene armScene(test::TestArm& arm, const Pose& p, const Pose& desired) {
  arm.pose(p.x, p.y, p.theta, p.q1, p.q2);
  Scene scene = sceneFromSystem(arm.system, arm.state);
  arm.pose(p.x, p.y, p.theta, desired.q1, desired.q2);
  Scene ghost = sceneFromSystem(arm.system, arm.state);
  return overlay(scene, ghost, GhostStyle());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "/tmp/spacearm_render_gallery";
  std::filesystem::create_directories(dir);
  const graphics::raster::Font font(test::fontPath(), graphics::raster::Hinting::Slight);
  test::TestArm arm;

  // Bounds of the whole motion (actual and desired), so that the camera is fixed.
  std::vector<Pose> motion;
  for (int i = 0; i <= 100; ++i) motion.push_back(poseAt(0.1 * i));
  Bounds motionBounds;
  for (const Pose& p : motion) {
    Pose d = poseAt(p.t + 0.5);
    motionBounds.extend(boundsOf(armScene(arm, p, d)));
  }

  const int W = 800, H = 600;
  Renderer renderer(W, H, 4);
  std::printf("GL: %s | %s | %d samples\n", renderer.glVersion().c_str(),
              renderer.glRenderer().c_str(), renderer.samples());
  const Camera cam = frameBounds(motionBounds, static_cast<double>(W) / H);

  // 1. One frame with caption.
  {
    const Pose p = poseAt(3.0), d = poseAt(3.5);
    Scene s = armScene(arm, p, d);
    graphics::raster::Image frame = renderer.render(s, cam);
    FrameStatus st;
    st.time = p.t;
    st.jointLabels = {"2", "3"};
    st.jointAngles = {p.q1, p.q2};
    st.torques = {1.234, -0.0004};
    writePng(dir + "/arm_frame.png", addCaption(frame, statusLines(st), font));
  }

  // 2. Timing: render + resolve + read-back of 800x600 4x MSAA frames. The machine may be
  // shared, so report the fastest frame and the mean, in wall time and in process CPU time
  // (llvmpipe renders on several threads).
  {
    const Pose p = poseAt(2.0), d = poseAt(2.5);
    Scene s = armScene(arm, p, d);
    renderer.render(s, cam);  // warm-up
    const int n = 40;
    double best = 1e9, total = 0;
    const std::clock_t c0 = std::clock();
    for (int i = 0; i < n; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      renderer.render(s, cam);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      best = std::min(best, ms);
      total += ms;
    }
    const double cpu = 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / n;
    std::printf("800x600 4x MSAA frame: fastest %.1f ms, mean %.1f ms wall; %.1f ms CPU\n", best,
                total / n, cpu);
  }

  // 3. Filmstrip of 6 poses.
  {
    const int w = 260, h = 195;
    Renderer small(w, h, 4);
    const Camera c = frameBounds(motionBounds, static_cast<double>(w) / h);
    std::vector<graphics::raster::Image> tiles;
    std::vector<std::string> labels;
    for (double t : filmstripTimes(0.0, 10.0, 6)) {
      Scene s = armScene(arm, poseAt(t), poseAt(t + 0.5));
      tiles.push_back(small.render(s, c));
      labels.push_back(timeLabel(t));
    }
    writePng(dir + "/filmstrip.png", makeFilmstrip(tiles, labels, font));
  }

  // 4. Side by side and overlay.
  {
    const Pose p = poseAt(4.0);
    arm.pose(p.x, p.y, p.theta, p.q1, p.q2);
    Scene a = sceneFromSystem(arm.system, arm.state);
    arm.pose(0, 0, 0, p.q1 + 0.3, p.q2 - 0.4);
    Scene b = sceneFromSystem(arm.system, arm.state);
    for (Solid& s : b.solids) {
      if (s.color.x() > 0.8f) s.color = Color(0.0f, 0.62f, 0.45f);
    }
    const auto vps = sideBySide(W, H, 2, 8);
    const Camera ca = frameBounds(motionBounds, static_cast<double>(vps[0].width) / vps[0].height);
    graphics::raster::Image img = renderSideBySide(renderer, {&a, &b}, {ca, ca}, 8);
    drawViewTitles(img, vps, {"free-floating system", "DEM"}, font);
    writePng(dir + "/side_by_side.png", img);
    GhostStyle g;
    g.opacity = 0.35f;
    writePng(dir + "/overlay.png", renderer.render(overlay(a, b, g), cam));
  }

  // 5. Animation.
  {
    const int w = 400, h = 300;
    Renderer small(w, h, 4);
    const Camera c = frameBounds(motionBounds, static_cast<double>(w) / h);
    std::vector<graphics::raster::Image> frames;
    for (int i = 0; i < 50; ++i) {
      const double t = 0.2 * i;
      Scene s = armScene(arm, poseAt(t), poseAt(t + 0.5));
      FrameStatus st;
      st.time = t;
      st.jointLabels = {"2", "3"};
      st.jointAngles = {poseAt(t).q1, poseAt(t).q2};
      CaptionStyle cs;
      cs.fontSizePx = 13;
      frames.push_back(addCaption(small.render(s, c), statusLines(st), font, cs));
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto bytes = encodeAnimatedWebp(frames);
    const auto t1 = std::chrono::steady_clock::now();
    writeFile(dir + "/arm.webp", std::string(bytes.begin(), bytes.end()));
    writePng(dir + "/anim_frame_10.png", frames[10]);
    std::printf("animated WebP: %zu frames, %zu bytes, %.0f ms to encode\n", frames.size(),
                bytes.size(), std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  // 6. Every primitive, lit, from a perspective camera looking down at an angle.
  {
    Scene s;
    auto at = [](double x, double y, double z, double angle = 0.0) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.translation() = Eigen::Vector3d(x, y, z);
      return T;
    };
    s.addBox(at(-1.2, 0.6, 0.15, 0.4), Eigen::Vector3d(0.3, 0.2, 0.15), Color(0.45f, 0.55f, 0.7f));
    s.addCylinder(at(0, 0.6, 0.12, -0.6), 0.12, 0.35, Color(0.9f, 0.6f, 0.0f));
    s.addSphere(Eigen::Vector3d(1.2, 0.6, 0.25), 0.25, Color(0.8f, 0.47f, 0.65f));
    test::addEllipsoid(s, at(-1.2, -0.6, 0.12, 0.3), Eigen::Vector3d(0.35, 0.2, 0.12),
                       Color(0.0f, 0.62f, 0.45f));
    s.addCone(at(0, -0.6, 0.0), 0.2, 0.45, Color(0.84f, 0.37f, 0.0f));
    test::addFrameAxes(s, at(1.2, -0.6, 0.0, 0.5), 0.4);
    Solid& wire = s.addSphere(Eigen::Vector3d(0.6, 0.0, 0.2), 0.18, Color(0.3f, 0.3f, 0.3f));
    wire.wireframe = true;
    s.addSegment(Eigen::Vector3d(-1.6, -1.1, 0), Eigen::Vector3d(1.6, -1.1, 0),
                 Color(0.2f, 0.2f, 0.25f), 3.0f);
    s.addBox(at(-0.6, 0.0, 0.1), Eigen::Vector3d(0.2, 0.2, 0.1), Color(0.2f, 0.3f, 0.9f), 0.3f);
    s.grid.offset = 0;
    Framing f;
    f.projection = Projection::Perspective;
    f.viewDirection = Eigen::Vector3d(0.0, 0.9, -1.0);
    const Camera pc = frameBounds(boundsOf(s), static_cast<double>(W) / H, f);
    graphics::raster::Image img = renderer.render(s, pc);
    char grid[64];
    std::snprintf(grid, sizeof grid, "grid %.2f m", gridSpacing(s, pc, W, H));
    writePng(dir + "/primitives.png", addCaption(img, {grid}, font));
  }
  std::printf("wrote %s\n", dir.c_str());
  return 0;
}
