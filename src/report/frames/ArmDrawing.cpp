// The stick figure, the equivalent base box and the URDF visuals, in the bodies' frames.
#include "report/frames/ArmDrawing.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "graphics/render/MeshFile.h"
#include "graphics/render/RenderError.h"
#include "model/DemParameters.h"
#include "report/frames/BaseBox.h"

namespace spacearm::report {

namespace {

using graphics::render::Color;
using graphics::render::Scene;

const Color kBaseColour(0.45f, 0.55f, 0.70f);
const Color kLinkColour(0.90f, 0.60f, 0.00f);  // Okabe-Ito orange
const Color kDemColour(0.00f, 0.62f, 0.45f);   // Okabe-Ito bluish green
const Color kJointColour(0.25f, 0.25f, 0.25f);
const Color kComColour(0.80f, 0.47f, 0.65f);  // Okabe-Ito reddish purple

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = p;
  return x;
}

// Where the ray from the box's centre along d leaves the box (the distance along the unit d).
double exitDistance(const EquivalentBox& box, const Eigen::Vector3d& unit) {
  const Eigen::Vector3d local = box.axes.transpose() * unit;
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (std::abs(local[k]) > 1e-12) t = std::min(t, box.half[k] / std::abs(local[k]));
  return t;
}

// The body's visuals added to `s`; false when none could be drawn (then it is a stick figure).
bool addVisuals(Scene& s, const std::vector<model::Visual>& visuals, const Color& colour,
                std::vector<std::string>& warnings) {
  bool drawn = false;
  for (const model::Visual& v : visuals) {
    switch (v.shape) {
      case model::Visual::Shape::Box:
        s.addBox(v.pose, v.size / 2, colour);
        break;
      case model::Visual::Shape::Cylinder: {
        Eigen::Isometry3d along_z = v.pose;
        along_z.rotate(graphics::render::rotationYTo(Eigen::Vector3d::UnitZ()));
        s.addCylinder(along_z, v.size.x(), v.size.z() / 2, colour);
        break;
      }
      case model::Visual::Shape::Sphere:
        s.addSphere(v.pose.translation(), v.size.x(), colour);
        break;
      case model::Visual::Shape::Mesh:
        try {
          auto mesh = std::make_shared<graphics::render::TriangleMesh>(
              graphics::render::readMeshFile(v.mesh_file));
          s.addMesh(Eigen::Affine3d(v.pose) * Eigen::Scaling(v.size), mesh, colour).twoSided = true;
        } catch (const graphics::render::RenderError& e) {
          warnings.push_back(std::string(e.what()) + ": its link is drawn as a stick figure");
          return false;
        }
        break;
    }
    drawn = true;
  }
  return drawn;
}

}  // namespace

ArmSizes armSizes(const model::ManipulatorParameters& params) {
  ArmSizes z;
  z.armLength = params.bodies.front().R.norm();
  for (std::size_t i = 1; i < params.bodies.size(); ++i)
    z.armLength += params.bodies[i].L.norm() + params.bodies[i].R.norm();
  const model::BodyParameters& base = params.bodies.front();
  const double box = 2 * equivalentBox(base.mass, base.inertia).half.maxCoeff();
  z.link = std::max({kLinkShare * z.armLength, kLinkFloorShare * (z.armLength + box), 1e-4});
  z.joint = 1.6 * z.link;
  z.com = 1.15 * z.link;
  z.tip = 1.25 * z.link;
  z.mount = 1.2 * z.link;
  z.marker = 1.7 * z.link;
  return z;
}

ArmDrawing::ArmDrawing(plant::PlantKind kind, const model::ManipulatorParameters& params)
    : sizes_(armSizes(params)) {
  const bool dem = kind == plant::PlantKind::Dem;
  const ArmSizes& z = sizes_;
  const std::size_t n = params.bodies.size();
  // Each body's inboard point (its joint; the base's centre of mass) and outboard point (the
  // next joint or the end effector), in its frame at its centre of mass.
  std::vector<Eigen::Vector3d> in(n), out(n);
  if (dem) {
    const model::DemParameters d = model::mapToDem(params);
    for (std::size_t i = 0; i < n; ++i) {
      in[i] = -d.links[i].lc;
      out[i] = d.links[i].W - d.links[i].lc;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      in[i] = i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(-params.bodies[i].L);
      out[i] = params.bodies[i].R;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    Scene s;
    const bool last = i + 1 == n;
    const Color colour = dem ? kDemColour : (i == 0 ? kBaseColour : kLinkColour);
    const bool visual = !dem && addVisuals(s, params.bodies[i].visuals, colour, warnings_);
    // A ball at most 0.2 of its link's length (short links of a long arm stay apart), but still
    // wider than the rod.
    const double rod = dem ? 0.6 * z.link : z.link;
    auto ball = [&](double r) {
      return std::min(r, std::max(0.2 * (out[i] - in[i]).norm(), 1.1 * rod));
    };
    if (visual) {
      // The joint as a dark disc on its axis, the visuals showing the link itself.
      if (i > 0) {
        Eigen::Isometry3d j = at(in[i]);
        j.linear() = graphics::render::rotationYTo(params.joint_axes[i - 1]);
        s.addCylinder(j, ball(0.8 * z.link), ball(1.3 * z.link), kJointColour);
      }
    } else if (i == 0 && !dem) {
      const EquivalentBox box = equivalentBox(params.bodies[0].mass, params.bodies[0].inertia);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = box.axes;
      s.addBox(pose, box.half, colour);
      const double reach = out[0].norm();
      if (reach > 0) {
        const Eigen::Vector3d u = out[0] / reach;
        const double from = exitDistance(box, u);
        if (from < reach) s.addRod(from * u, out[0], z.mount, colour);
      }
    } else {
      if ((out[i] - in[i]).norm() > 1e-12) s.addRod(in[i], out[i], rod, colour);
      s.addSphere(in[i], ball(dem ? (i == 0 ? 1.4 : 1.2) * z.link : z.joint), kJointColour);
      s.addSphere(Eigen::Vector3d::Zero(), ball(dem ? 0.8 * z.link : z.com), kComColour);
    }
    if (last) s.addSphere(out[i], ball(dem ? 0.9 * z.link : z.tip), colour);
    bodies_.push_back(std::move(s));
  }
}

Scene ArmDrawing::posed(const plant::Plant& plant, const SimTK::State& state) const {
  Scene scene;
  const SimTK::SimbodyMatterSubsystem& matter = plant.matter();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const SimTK::Transform& X =
        matter.getMobilizedBody(SimTK::MobilizedBodyIndex(static_cast<int>(i) + 1))
            .getBodyTransform(state);
    Eigen::Affine3d A = Eigen::Affine3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) A.linear()(r, c) = X.R()[r][c];
      A.translation()[r] = X.p()[r];
    }
    for (graphics::render::Solid s : bodies_[i].solids) {
      s.transform = A * s.transform;
      scene.solids.push_back(std::move(s));
    }
  }
  return scene;
}

}  // namespace spacearm::report
