// The scenes of a pose (the two plants, the desired ghost, the overlay, C0's marker and the grid)
// and the one framing of the run they are seen in.
#include <algorithm>
#include <cmath>

#include "graphics/render/Compose.h"
#include "report/frames/ArmFramesImpl.h"

namespace spacearm::report {

namespace {

// The share of its distance from a perspective eye the overlay's ghost keeps: in front of the
// links it lies along (which keep all of theirs), and beyond the near plane, which the framing
// puts at half the nearest content's distance.
constexpr double kPerspectiveGhostDistance = 0.6;

using graphics::render::Color;
using graphics::render::Scene;

const Color kComMarker(0.42f, 0.16f, 0.36f);  // darker than the bodies' COM spheres

// A point from its coordinates along axes a and b of a plane normal to axis n at offset.
Eigen::Vector3d inPlane(int n, double offset, double u, double v) {
  Eigen::Vector3d p;
  p[(n + 1) % 3] = u;
  p[(n + 2) % 3] = v;
  p[n] = offset;
  return p;
}

// C0 (or the DEM pivot): a circle with a cross through it in the plane normal to world axis n
// at `offset` along it (the origin's projection onto that plane), above every solid; of radius r
// (ArmSizes::marker), its cross reaching 1.75 r.
void addComMarker(Scene& scene, int n, double offset, double r) {
  const double arm = 1.75 * r;
  const Eigen::Vector3d c = inPlane(n, offset, 0, 0);
  scene.addSegment(c - inPlane(n, 0, arm, 0), c + inPlane(n, 0, arm, 0), kComMarker, 2.0f);
  scene.addSegment(c - inPlane(n, 0, 0, arm), c + inPlane(n, 0, 0, arm), kComMarker, 2.0f);
  const int count = 32;
  for (int i = 0; i < count; ++i) {
    const double a0 = 2 * EIGEN_PI * i / count, a1 = 2 * EIGEN_PI * (i + 1) / count;
    scene.addSegment(c + r * inPlane(n, 0, std::cos(a0), std::sin(a0)),
                     c + r * inPlane(n, 0, std::cos(a1), std::sin(a1)), kComMarker, 2.0f);
  }
}

// The world axis a view looks most along (z on ties): the grid's plane is normal to it.
int mainAxis(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = direction.cwiseAbs();
  int n = 2;
  for (int k : {0, 1})
    if (d[k] > d[n] + 1e-9) n = k;
  return n;
}

// Farther than any part of any pose reaches from C0.
double ghostLift(const model::ManipulatorParameters& params) {
  double reach = 0;
  for (const auto& b : params.bodies) reach += b.L.norm() + b.R.norm();
  return 2 * reach + 0.5;
}

}  // namespace

graphics::render::Scene ArmFrames::Impl::systemScene(const plant::Plant& p,
                                                     const ArmDrawing& drawing, SimTK::State& s,
                                                     std::size_t row) const {
  p.setPose(s, q[row], attitude[row]);
  Scene scene = drawing.posed(p, s);
  if (desired()) {
    p.setPose(s, qd[row], attitude[row]);
    graphics::render::GhostStyle g;
    g.opacity = opt.desired_opacity;
    g.tint = true;
    g.tintMix = 0.45f;
    g.group = 1;
    scene = graphics::render::overlay(scene, drawing.posed(p, s), g);
  }
  return scene;
}

std::vector<Scene> ArmFrames::Impl::scenes(std::size_t row, Decor decor,
                                           const graphics::render::Camera* view) const {
  std::vector<Scene> out;
  Scene a = systemScene(*ff, *ffDrawing, ffState, row);
  Scene b = systemScene(*dem, *demDrawing, demState, row);
  if (sideBySide()) {
    out.push_back(std::move(a));
    out.push_back(std::move(b));
  } else if (!opt.show_dem) {
    out.push_back(std::move(a));
  } else {
    // The DEM's own solids as a second ghost group (its desired ghost is left out: the
    // free-floating one shows the desired pose).
    graphics::render::GhostStyle g;
    g.opacity = opt.dem_ghost_opacity;
    g.group = 2;
    Scene ghost = b;
    ghost.solids.erase(
        std::remove_if(ghost.solids.begin(), ghost.solids.end(),
                       [](const graphics::render::Solid& s) { return s.opacity < 1; }),
        ghost.solids.end());
    // Lifted towards the camera without moving its pixels, so that it is seen over the
    // free-floating links it lies along, not hidden by them: along the view in an
    // orthographic camera, along each point's own ray (scaled about the eye) in perspective.
    if (view && view->projection == graphics::render::Projection::Perspective) {
      const Eigen::Affine3d towards_eye = Eigen::Translation3d(view->eye) *
                                          Eigen::Scaling(kPerspectiveGhostDistance) *
                                          Eigen::Translation3d(-view->eye);
      for (graphics::render::Solid& s : ghost.solids) s.transform = towards_eye * s.transform;
    } else {
      for (graphics::render::Solid& s : ghost.solids) s.transform.pretranslate(lift);
    }
    out.push_back(graphics::render::overlay(a, ghost, g));
  }
  if (decor != Decor::None) {
    for (Scene& s : out) {
      if (opt.show_com) addComMarker(s, gridAxis, markerOffset, ffDrawing->sizes().marker);
      if (decor == Decor::All) {
        s.segments.insert(s.segments.end(), taskPath.begin(), taskPath.end());
        s.segments.insert(s.segments.end(), taskCross.begin(), taskCross.end());
      }
      s.grid.normal = gridAxis;
      s.grid.offset = gridOffset;
      s.grid.spacing = gridStep;
      if (!planView) s.lighting.toLight = toLight;
    }
  }
  return out;
}

void ArmFrames::Impl::chooseView(const model::ManipulatorParameters& params) {
  planar = planarMotion(params, attitude);
  framing = frameViewFraming(opt.view, planar);
  const graphics::render::Framing top = graphics::render::topView();
  planView = framing.projection == top.projection && framing.viewDirection == top.viewDirection &&
             framing.up == top.up;
  gridAxis = mainAxis(framing.viewDirection);
  // The light of the plan view, (-0.35, 0.45, 1) in its camera basis (right, up, towards the
  // eye), turned with the camera.
  const Eigen::Vector3d f = framing.viewDirection.normalized();
  Eigen::Vector3d r = f.cross(framing.up);
  if (r.norm() < 1e-12) r = f.unitOrthogonal();
  r.normalize();
  const Eigen::Vector3d u = r.cross(f);
  toLight = (-0.35 * r + 0.45 * u - 1.0 * f).normalized();
  if (framing.projection == graphics::render::Projection::Orthographic)
    lift = -f * ghostLift(params);
}

void ArmFrames::Impl::frameTheRun() {
  // A row whose angles (joints, desired joints, base attitude) all lie within kSkip of the last
  // row framed is skipped: no point of it is more than ~1.5 cm (kSkip times the reach, per
  // angle) from where that row put it, well inside the framing's margin; runs that settle then
  // cost a few poses, not thousands.
  constexpr double kSkip = 2e-3;  // rad
  // In world axes (for the grid and the marker) and in the camera's (for the framing: an
  // oblique view fits the motion itself, not the corners of its world box).
  graphics::render::Bounds solids, in_view;
  const Eigen::Matrix3d basis = graphics::render::viewBasis(framing);
  std::size_t last = 0;
  const std::size_t rows = t.size();
  for (std::size_t r = 0; r < rows; ++r) {
    if (r > 0 && r + 1 < rows) {
      double d = (q[r] - q[last]).cwiseAbs().maxCoeff();
      if (desired()) d = std::max(d, (qd[r] - qd[last]).cwiseAbs().maxCoeff());
      d = std::max(d, attitude[r].angularDistance(attitude[last]));
      if (d < kSkip) continue;
    }
    last = r;
    for (const Scene& s : scenes(r, Decor::None)) {
      solids.extend(graphics::render::boundsOf(s));
      in_view.extend(graphics::render::boundsOf(s, basis));
    }
  }
  const double span = std::max(solids.size().maxCoeff(), 1e-3);
  // The grid on the far side of the motion, seen from the camera, the marker on the near side:
  // over every solid in an orthographic view (where that does not move its pixels), at C0 itself
  // in perspective.
  const int n = gridAxis;
  const bool fromBelow = framing.viewDirection[n] > 0;  // the camera looks towards +axis
  gridOffset = fromBelow ? solids.max[n] + 0.02 * span : solids.min[n] - 0.02 * span;
  const bool ortho = framing.projection == graphics::render::Projection::Orthographic;
  markerOffset =
      !ortho ? 0.0 : (fromBelow ? solids.min[n] - 0.05 * span : solids.max[n] + 0.05 * span);
  motion = solids;
  Scene marker;
  addComMarker(marker, n, markerOffset, ffDrawing->sizes().marker);
  if (opt.show_com) {
    motion.extend(graphics::render::boundsOf(marker));
    in_view.extend(graphics::render::boundsOf(marker, basis));
  }
  if (task()) {
    motion.extend(graphics::render::boundsOf(taskOutline()));
    in_view.extend(graphics::render::boundsOf(taskOutline(), basis));
  }
  camera = graphics::render::frameViewBounds(
      in_view, static_cast<double>(opt.width) / (opt.height - viewBand), framing);
  graphics::render::Framing tileFraming = framing;
  tileFraming.margin = 0.09;  // a few pixels more than the frame's 6 % on small tiles
  tileCamera = graphics::render::frameViewBounds(
      in_view, static_cast<double>(opt.tile_width) / (opt.tile_height - tileBand), tileFraming);
  // The grid step of the frame's view, kept for the tiles too.
  Scene probe = scenes(0, Decor::None).front();
  probe.grid.normal = n;
  probe.grid.offset = gridOffset;
  gridStep = graphics::render::gridSpacing(probe, camera, opt.width, opt.height - viewBand);
}

}  // namespace spacearm::report
