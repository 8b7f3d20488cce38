// DecorativeGeometryImplementation visitor turning Simbody decorations into scene primitives.
// Compiled as C++17: Simbody 3.7's headers do not compile as C++20 (ambiguous reversed
// operator== of its index types).
#include "graphics/render/SimbodyScene.h"

#include <Simbody.h>

#include <memory>
#include <string>

#include "graphics/render/Meshes.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

Eigen::Affine3d toEigen(const SimTK::Transform& X) {
  Eigen::Affine3d A = Eigen::Affine3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) A.linear()(i, j) = X.R()[i][j];
    A.translation()[i] = X.p()[i];
  }
  return A;
}

Eigen::Vector3d toEigen(const SimTK::Vec3& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Affine3d placed(const Eigen::Matrix3d& R, const Eigen::Vector3d& p,
                       const Eigen::Vector3d& scale) {
  Eigen::Affine3d A = Eigen::Affine3d::Identity();
  A.linear() = R * scale.asDiagonal();
  A.translation() = p;
  return A;
}

class SceneBuilder : public SimTK::DecorativeGeometryImplementation {
 public:
  SceneBuilder(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state, Scene& scene,
               const DecorationOptions& options, DecorationStats& stats)
      : matter_(matter), state_(state), scene_(scene), options_(options), stats_(stats) {}

  void implementPointGeometry(const SimTK::DecorativePoint& g) override {
    if (!begin(g)) return;
    scene_.addSphere(geomToWorld(g) * toEigen(g.getPoint()), options_.pointRadius, color(g),
                     opacity(g));
    ++stats_.drawn;
  }

  void implementLineGeometry(const SimTK::DecorativeLine& g) override {
    if (!begin(g)) return;
    const Eigen::Affine3d A = geomToWorld(g);
    const double t = g.getLineThickness();
    scene_.addSegment(A * toEigen(g.getPoint1()), A * toEigen(g.getPoint2()), color(g),
                      t > 0 ? static_cast<float>(t) : options_.defaultLineWidthPx, opacity(g));
    ++stats_.drawn;
  }

  void implementBrickGeometry(const SimTK::DecorativeBrick& g) override {
    addSolid(g, Shape::Box, Eigen::Affine3d(Eigen::Scaling(toEigen(g.getHalfLengths()))));
  }

  void implementCylinderGeometry(const SimTK::DecorativeCylinder& g) override {
    const double r = g.getRadius(), h = g.getHalfHeight();
    addSolid(g, Shape::Cylinder, Eigen::Affine3d(Eigen::Scaling(r, h, r)));
  }

  void implementCircleGeometry(const SimTK::DecorativeCircle& g) override {
    // A thin disc in the x-y plane: the unit cylinder's y axis turned onto z.
    const double r = g.getRadius();
    addSolid(g, Shape::Cylinder,
             placed(rotationYTo(Eigen::Vector3d::UnitZ()), Eigen::Vector3d::Zero(),
                    Eigen::Vector3d(r, options_.circleThickness / 2, r)));
  }

  void implementSphereGeometry(const SimTK::DecorativeSphere& g) override {
    addSolid(g, Shape::Sphere,
             Eigen::Affine3d(Eigen::Scaling(Eigen::Vector3d::Constant(g.getRadius()))));
  }

  void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid& g) override {
    addSolid(g, Shape::Sphere, Eigen::Affine3d(Eigen::Scaling(toEigen(g.getRadii()))));
  }

  void implementFrameGeometry(const SimTK::DecorativeFrame& g) override {
    if (!begin(g)) return;
    const Eigen::Affine3d A = geomToWorld(g);
    const double L = g.getAxisLength();
    const bool colourSet = g.getColor()[0] >= 0;
    const Color rgb[3] = {Color(0.84f, 0.19f, 0.15f), Color(0.20f, 0.63f, 0.17f),
                          Color(0.17f, 0.35f, 0.80f)};
    for (int i = 0; i < 3; ++i) {
      arrow(g, A, Eigen::Vector3d::Zero(), Eigen::Vector3d::Unit(i) * L, 0.025 * L, 0.22 * L,
            colourSet ? color(g) : rgb[i]);
    }
    ++stats_.drawn;
  }

  void implementTextGeometry(const SimTK::DecorativeText&) override { ++stats_.skipped; }

  void implementMeshGeometry(const SimTK::DecorativeMesh& g) override {
    if (!begin(g)) return;
    mesh(g, g.getMesh());
  }

  void implementMeshFileGeometry(const SimTK::DecorativeMeshFile& g) override {
    if (!begin(g)) return;
    try {
      mesh(g, g.getMesh());
    } catch (const std::exception& e) {
      throw RenderError("DecorativeMeshFile " + g.getMeshFile() + " cannot be loaded: " + e.what());
    }
  }

  void implementTorusGeometry(const SimTK::DecorativeTorus& g) override {
    if (!begin(g)) return;
    auto m =
        std::make_shared<TriangleMesh>(makeTorus(g.getTorusRadius(), g.getTubeRadius(), 64, 24));
    Solid& s = scene_.addMesh(geomToWorld(g), m, color(g), opacity(g));
    s.wireframe = wireframe(g);
    ++stats_.drawn;
  }

  void implementArrowGeometry(const SimTK::DecorativeArrow& g) override {
    if (!begin(g)) return;
    const Eigen::Vector3d a = toEigen(g.getStartPoint()), b = toEigen(g.getEndPoint());
    const double tip = g.getTipLength();
    arrow(g, geomToWorld(g), a, b, 0.12 * tip, tip, color(g));
    ++stats_.drawn;
  }

  void implementConeGeometry(const SimTK::DecorativeCone& g) override {
    const double r = g.getBaseRadius(), h = g.getHeight();
    addSolid(g, Shape::Cone,
             placed(rotationYTo(toEigen(g.getDirection())), toEigen(g.getOrigin()),
                    Eigen::Vector3d(r, h, r)));
  }

 private:
  // One unit shape placed by `local` in the decoration's frame, unless hidden (counted).
  void addSolid(const SimTK::DecorativeGeometry& g, Shape shape, const Eigen::Affine3d& local) {
    if (!begin(g)) return;
    add(g, shape, geomToWorld(g) * local);
    ++stats_.drawn;
  }

  // False (and counted) when hidden.
  bool begin(const SimTK::DecorativeGeometry& g) {
    if (g.getRepresentation() == SimTK::DecorativeGeometry::Hide) {
      ++stats_.hidden;
      return false;
    }
    return true;
  }

  Eigen::Affine3d geomToWorld(const SimTK::DecorativeGeometry& g) const {
    const int id = g.getBodyId();
    if (id < 0 || id >= matter_.getNumBodies()) {
      throw RenderError("a decoration names body " + std::to_string(id) +
                        ", but the system has bodies 0.." +
                        std::to_string(matter_.getNumBodies() - 1));
    }
    const SimTK::Transform& X_GB =
        matter_.getMobilizedBody(SimTK::MobilizedBodyIndex(id)).getBodyTransform(state_);
    const SimTK::Vec3& s = g.getScaleFactors();
    Eigen::Vector3d scale;
    for (int i = 0; i < 3; ++i) scale[i] = s[i] > 0 ? s[i] : 1.0;
    return toEigen(X_GB * g.getTransform()) * Eigen::Scaling(scale);
  }

  Color color(const SimTK::DecorativeGeometry& g) const {
    const SimTK::Vec3& c = g.getColor();
    if (c[0] < 0) return options_.defaultColor;
    return Color(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
  }

  static float opacity(const SimTK::DecorativeGeometry& g) {
    const double o = g.getOpacity();
    return o < 0 ? 1.0f : static_cast<float>(std::min(o, 1.0));
  }

  static bool wireframe(const SimTK::DecorativeGeometry& g) {
    return g.getRepresentation() == SimTK::DecorativeGeometry::DrawWireframe;
  }

  void add(const SimTK::DecorativeGeometry& g, Shape shape, const Eigen::Affine3d& A) {
    Solid s;
    s.shape = shape;
    s.transform = A;
    s.color = color(g);
    s.opacity = opacity(g);
    s.wireframe = wireframe(g);
    scene_.solids.push_back(s);
  }

  // An arrow from a to b in the geometry frame A: a rod and a cone tip.
  void arrow(const SimTK::DecorativeGeometry& g, const Eigen::Affine3d& A, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b, double shaftRadius, double tipLength, const Color& c) {
    const Eigen::Vector3d d = b - a;
    const double len = d.norm();
    if (len <= 0) return;
    const Eigen::Vector3d u = d / len;
    const double tip = std::min(tipLength, len);
    const Eigen::Matrix3d R = rotationYTo(u);
    const Eigen::Vector3d base = b - u * tip;
    const double shaft = len - tip;
    Solid s;
    s.color = c;
    s.opacity = opacity(g);
    s.wireframe = wireframe(g);
    if (shaft > 0) {
      s.shape = Shape::Cylinder;
      s.transform =
          A * placed(R, (a + base) / 2, Eigen::Vector3d(shaftRadius, shaft / 2, shaftRadius));
      scene_.solids.push_back(s);
    }
    const double coneRadius = std::max(2.5 * shaftRadius, 0.3 * tip);
    s.shape = Shape::Cone;
    s.transform = A * placed(R, base, Eigen::Vector3d(coneRadius, tip, coneRadius));
    scene_.solids.push_back(s);
  }

  void mesh(const SimTK::DecorativeGeometry& g, const SimTK::PolygonalMesh& pm) {
    auto m = std::make_shared<TriangleMesh>();
    for (int f = 0; f < pm.getNumFaces(); ++f) {
      const int n = pm.getNumVerticesForFace(f);
      if (n < 3) continue;
      const Eigen::Vector3d p0 = toEigen(pm.getVertexPosition(pm.getFaceVertex(f, 0)));
      for (int k = 1; k + 1 < n; ++k) {
        const Eigen::Vector3d p1 = toEigen(pm.getVertexPosition(pm.getFaceVertex(f, k)));
        const Eigen::Vector3d p2 = toEigen(pm.getVertexPosition(pm.getFaceVertex(f, k + 1)));
        Eigen::Vector3d nrm = (p1 - p0).cross(p2 - p0);
        if (nrm.norm() <= 0) continue;
        nrm.normalize();
        for (const Eigen::Vector3d* p : {&p0, &p1, &p2}) {
          m->positions.push_back(p->cast<float>());
          m->normals.push_back(nrm.cast<float>());
          m->indices.push_back(static_cast<std::uint32_t>(m->positions.size() - 1));
        }
      }
    }
    if (m->indices.empty()) return;
    Solid& s = scene_.addMesh(geomToWorld(g), m, color(g), opacity(g));
    s.twoSided = true;
    s.wireframe = wireframe(g);
    ++stats_.drawn;
  }

  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::State& state_;
  Scene& scene_;
  const DecorationOptions& options_;
  DecorationStats& stats_;
};

}  // namespace

DecorationStats appendDecorations(const SimTK::MultibodySystem& system, const SimTK::State& state,
                                  Scene& scene, const DecorationOptions& options) {
  if (!system.systemTopologyHasBeenRealized()) {
    throw RenderError("appendDecorations: the system's topology has not been realized");
  }
  if (state.getSystemStage() < SimTK::Stage::Position) {
    throw RenderError(
        "appendDecorations: the state must be realized to Stage::Position, but it is "
        "at Stage::" +
        state.getSystemStage().getName());
  }
  const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  DecorationStats stats;
  SceneBuilder builder(matter, state, scene, options, stats);
  for (SimTK::Stage stage = SimTK::Stage::Topology; stage <= SimTK::Stage::Position; ++stage) {
    SimTK::Array_<SimTK::DecorativeGeometry> geometry;
    system.calcDecorativeGeometryAndAppend(state, stage, geometry);
    for (const SimTK::DecorativeGeometry& g : geometry) g.implementGeometry(builder);
  }
  return stats;
}

Scene sceneFromSystem(const SimTK::MultibodySystem& system, const SimTK::State& state,
                      const DecorationOptions& options, DecorationStats* stats) {
  Scene scene;
  const DecorationStats s = appendDecorations(system, state, scene, options);
  if (stats) *stats = s;
  return scene;
}

}  // namespace spacearm::graphics::render
